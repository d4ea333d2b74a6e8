# Scenario K1g — K1 (k1_priority_switching.yaml) with gravity ON and the
# LWR4's real torque limits (the URDF efforts 176/176/100/100/100/38/38 N m)
# instead of |tau| <= 2 N m. Otherwise as K1: tasks 1 end effector (lwr_ee),
# 2 elbow (lwr_elbow), 3 posture (target: the initial configuration); kp 30
# kd 20; GHC with regularization 0.01; |qdot| <= 1 rad/s; the end-effector
# target (-0.2, 0, 0.3) lies behind the obstacle plane x = -0.4 (min distance 0.02 m).
#
# Hierarchy sequence (phases of 8 s; each switch is a 1 s cosine transition of
# the alphas that change, starting at the phase's beginning):
#   0-8 s  2▷1▷3    8-16 s  1▷2▷3    16-24 s  1▷3▷2    24-32 s  3▷1▷2
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/k1g_priority_switching_gravity.yaml
name: k1g_priority_switching_gravity
controller: k1g_controller.yaml
duration: 32
gravity: true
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
