# Scenario K1 — priority switching on the KUKA LWR4 (the GHC paper's KUKA
# experiment). Tasks: 1 end effector (lwr_ee), 2 elbow (lwr_elbow), 3 posture
# (target: the initial configuration); static targets, kp 30 kd 20; GHC with
# regularization 0.01; |qdot| <= 1 rad/s, |tau| <= 2 N m; gravity off.
# The end-effector target (-0.2, 0, 0.3) lies behind the obstacle plane
# x = -0.4 (normal -x; the end effector starts at x = -0.66): the end effector
# cannot reach its target and is held 0.02 m in front of the plane.
#
# Hierarchy sequence (phases of 8 s; each switch is a 1 s cosine transition of
# the alphas that change, starting at the phase's beginning):
#   0-8 s  2▷1▷3    8-16 s  1▷2▷3    16-24 s  1▷3▷2    24-32 s  3▷1▷2
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/k1_priority_switching.yaml
name: k1_priority_switching
controller: k1_controller.yaml
duration: 32
gravity: false
ee_frame: lwr_ee
scene:
  - name: obstacle               # the obstacle-plane constraint's plane, for the log (no contact)
    type: plane
    normal: [-1, 0, 0]
    offset: 0.4
    collision: false
obstacle: {frame: lwr_ee, object: obstacle}
timeline:
  - at: 0
    hierarchy: {name: "2▷1▷3", levels: [[elbow], [end_effector], [posture]], duration: 0}
  - at: 8
    hierarchy: {name: "1▷2▷3", levels: [[end_effector], [elbow], [posture]], duration: 1}
  - at: 16
    hierarchy: {name: "1▷3▷2", levels: [[end_effector], [posture], [elbow]], duration: 1}
  - at: 24
    hierarchy: {name: "3▷1▷2", levels: [[posture], [end_effector], [elbow]], duration: 1}
