# Scenario H4 on the real iCub model (issue #6, docs/estimation.md §5): ../h4_forearm_press.yaml
# with iCubGenova04 from ../shared/models (controller h4_controller.yaml), fixed base: the right
# forearm is held level (elbow pi/2) 1 mm above a narrow static box centred under the r_forearm
# frame, then at 1 s the elbow target is lowered by 0.5 rad (1 s cosine ramp) and the forearm
# presses on the box. iCub's six F/T sensors (the URDF's fixed joints *_arm_ft_sensor,
# *_leg_ft_sensor, *_foot_ft_sensor) are simulated from Bullet's state and logged;
# ContactWrenchEstimator (a pure force at r_forearm) runs on the right arm's and its force is
# compared with Bullet's contact force between the robot and the box.
# iCubGenova04's collision geometry is meshes only, which the sandbox skips: robot_colliders gives
# the right forearm a cylinder of radius 0.02 m (the forearm of iCub's own simulator,
# robotology/icub-main iCubSimulation) along the wrist pronation axis, from the elbow to the wrist
# (0.142 m; docs/models.md §3); it is the robot's only collider.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/icub/h4_forearm_press.yaml
name: icub_h4_forearm_press
controller: h4_controller.yaml
duration: 4
gravity: true
ee_frame: r_forearm
scene:
  # At elbow pi/2 r_forearm is at (-0.0614, 0.1094, 0.0007), the forearm axis along -x, its
  # cylinder's bottom at z = -0.0193: the box top at -0.0203.
  - {name: box, type: box, size: [0.02, 0.08, 0.04], pose: [-0.0614, 0.1094, -0.0403]}
robot_colliders:
  # along u = (-0.9659, 0, 0.2588) in r_forearm (the r_wrist_prosup axis), from the elbow's
  # projection (s = -0.036) to the wrist (s = 0.107): centre s = 0.0354; the cylinder's z turned
  # onto u (75 deg about -y).
  - {frame: r_forearm, type: cylinder, radius: 0.02, length: 0.142, pose: [-0.0342, 0, 0.00916, 0, -0.6087614, 0, 0.7933533]}
ft_sensors: [l_arm_ft_sensor, r_arm_ft_sensor, l_leg_ft_sensor, r_leg_ft_sensor, l_foot_ft_sensor, r_foot_ft_sensor]
wrench_estimation: {sensor: r_arm_ft_sensor, contact_frame: r_forearm, type: force, object: box, settle: 1.0}
timeline:
  - at: 1
    set_target: {task: press, value: [1.0707963267948966], duration: 1}
