# Scenario H3 (issue 6; Arslan's torque minimisation): humanoid32 on both
# feet, the CoM on a lateral sinusoid of 0.05 m at 1 rad/s (period 2 pi s)
# from t = 0.5 s; min-torque with friction pyramids (mu 1), CoP inside the soles and |M_x| <= 4 N m per foot.
# The three H3 runs differ only in the solver's force distribution; the stance
# (a 0.065 rad forward lean at the ankles, CoM above the sole centres) is in the controller.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h3_min_torque_min_torque_bounded.yaml
name: h3_min_torque_min_torque_bounded
controller: h3_controller_min_torque_bounded.yaml
duration: 20
gravity: true
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
feet:
  - {frame: l_sole, size: [0.14, 0.06]}
  - {frame: r_sole, size: [0.14, 0.06]}
com_task: com
timeline:
  - at: 0.5
    trajectory: {task: com, type: sinusoid, amplitude: [0, 0.05, 0], period: 6.283185307179586}
