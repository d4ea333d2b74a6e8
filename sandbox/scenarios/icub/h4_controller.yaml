# Controller of the iCub H4 scenario (icub/h4_forearm_press.yaml): the tasks and solver of
# ../h4_controller.yaml (humanoid32) on the real iCub model iCubGenova04, read from ../shared
# beside the project (never copied into it), on a FIXED base (root_link at the world origin; iCub's
# root frame has x backward, so the robot faces -x), gravity on. Two joint-space tasks under GHC:
# the right elbow (1) above a whole-body posture (2). The right elbow starts at pi/2 (forearm
# level, pointing forward, 0.7 mm above the root's height); the scenario lowers its target so that
# the forearm presses on a box.
robot:
  urdf: ../../../../shared/models/icub_genova04/model.urdf
  base: fixed
control_period: 0.001

initial_state:
  # iCub's elbow range is [0.26, 1.85] rad: the left elbow at 0.5 instead of the neutral 0.
  joints: {r_elbow: 1.5707963267948966, l_elbow: 0.5}

tasks:
  - name: press
    type: posture
    joints: [r_elbow]
    target: [1.5707963267948966]
    kp: 400
    kd: 40
  - name: posture
    type: posture
    target: hold               # the initial configuration (humanoid32: the neutral one)
    kp: 100
    kd: 20

constraints:
  - name: dynamics
    type: equation-of-motion

levels: [[press], [posture]]
solver:
  type: ghc
