# Scenario H3 on the real iCub model (issue 6; Arslan's torque minimisation):
# ../h3_min_torque_min_torque_bounded.yaml with iCubGenova04 from ../shared/models: both
# feet on a floor with friction 1, the CoM on a lateral sinusoid of 0.05 m at
# 1 rad/s (period 2 pi s) from t = 0.5 s; min-torque with friction pyramids (mu 1), CoP inside the soles and |M_x| <= 4 N m per foot.
# The three iCub H3 runs differ only in the controller's force distribution;
# stance, sole colliders and feet as icub/h2a_com_sinusoid.yaml (see there).
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/icub/h3_min_torque_min_torque_bounded.yaml
name: icub_h3_min_torque_min_torque_bounded
controller: h3_controller_min_torque_bounded.yaml
duration: 20
gravity: true
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
robot_colliders:
  - {frame: l_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, 0.005, 0.01]}
  - {frame: r_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, -0.005, 0.01]}
feet:
  - {frame: l_sole, size: [0.16, 0.072], center: [0.0265, 0.005]}
  - {frame: r_sole, size: [0.16, 0.072], center: [0.0265, -0.005]}
com_task: com
timeline:
  - at: 0.5
    trajectory: {task: com, type: sinusoid, amplitude: [0, 0.05, 0], period: 6.283185307179586}
