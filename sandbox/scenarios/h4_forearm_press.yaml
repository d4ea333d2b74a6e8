# Scenario H4 — F/T sensing in Bullet (issue #6, docs/estimation.md §5): humanoid32 on a fixed
# base holds its right forearm level (elbow pi/2) above a narrow static box centred under the
# r_forearm frame (1 mm gap), then at 1 s the elbow target is lowered by 0.5 rad (1 s cosine ramp)
# and the forearm presses on the box. The six F/T sensors' readings (simulated from Bullet's
# state: Newton-Euler over the links beyond each sensor, not Bullet 3.24's wrong joint feedback)
# are logged; ContactWrenchEstimator (a pure force at r_forearm) runs on them and its force is
# compared with the one of Bullet's contact manifolds between the robot and the box (only the
# forearm touches it): wrench_estimation_rms_error from 1 s after the first contact (0.022 N,
# docs/results.md H4), plot wrench_estimation.png.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h4_forearm_press.yaml
name: h4_forearm_press
controller: h4_controller.yaml
duration: 4
gravity: true
# No Bullet end stops (docs/sandbox.md): the right wrist yaw goes 1.25 rad above its URDF upper limit (max_position_violation 1.25 without end stops); with end stops the estimation error grows (issue 14 notes).
end_stops: false
ee_frame: r_forearm
scene:
  # r_forearm at elbow pi/2: (0.0715, -0.12, 0.016); forearm cylinder radius 0.022.
  - {name: box, type: box, size: [0.02, 0.08, 0.04], pose: [0.0715, -0.12, -0.027]}
ft_sensors: [l_arm_ft_joint, r_arm_ft_joint, l_leg_ft_joint, r_leg_ft_joint, l_foot_ft_joint, r_foot_ft_joint]
wrench_estimation: {sensor: r_arm_ft_joint, contact_frame: r_forearm, type: force, object: box, settle: 1.0}
timeline:
  - at: 1
    set_target: {task: press, value: [1.0707963267948966], duration: 1}
