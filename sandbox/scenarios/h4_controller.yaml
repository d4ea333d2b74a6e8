# Controller of scenario H4 (h4_forearm_press.yaml): humanoid32 with a FIXED base (root at the
# world origin), gravity on. Two joint-space tasks under GHC: the right elbow (1) above a
# whole-body posture (2, the neutral configuration). The elbow starts at pi/2 (forearm level,
# pointing forward); the scenario lowers its target so that the forearm presses on a box.
robot:
  urdf: ../models/humanoid32.urdf
  base: fixed
control_period: 0.001

initial_state:
  joints: {r_elbow: 1.5707963267948966}

tasks:
  - name: press
    type: posture
    joints: [r_elbow]
    target: [1.5707963267948966]
    kp: 400
    kd: 40
  - name: posture
    type: posture
    kp: 100
    kd: 20

constraints:
  - name: dynamics
    type: equation-of-motion

levels: [[press], [posture]]
solver:
  type: ghc
