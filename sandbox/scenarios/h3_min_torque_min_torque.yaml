# Scenario H3 (issue 6; Arslan's torque minimisation): humanoid32 on both
# feet, the CoM on a lateral sinusoid of 0.05 m at 1 rad/s (period 2 pi s)
# from t = 0.5 s; min-torque (f_0 = argmin |tau|^2 over the null space of A)
# with the CoP inside the soles as its only bound (not Arslan's unconstrained
# run, which cannot stand on unilateral contacts: h3_controller_min_torque.yaml).
# The three H3 runs differ only in the solver's force distribution; the stance
# (a 0.065 rad forward lean at the ankles, CoM above the sole centres) is in the controller.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h3_min_torque_min_torque.yaml
name: h3_min_torque_min_torque
controller: h3_controller_min_torque.yaml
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
