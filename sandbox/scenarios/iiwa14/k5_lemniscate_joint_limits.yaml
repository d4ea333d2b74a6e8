# Scenario K5 — joint limits that stay feasible (issue 14): the iiwa14's end
# effector on a lemniscate (period 4 s) whose near lobe lies closer to the
# shoulder than the elbow can fold (without joint limits in the controller
# iiwa_joint_4 is driven into its end stop at -2.09 rad, 0.67 mrad past it;
# without the end stop it reaches -2.49 rad), under
# hard joint position limits (margin 0.05 rad). With the viable bounds (the
# default) every step is solved as posed and the elbow stops at its margin;
# with `formulation: one-period` (the GHC paper's bound) the joint reaches its
# margin at speed and the QP turns infeasible (docs/results.md, K5).
# Bullet holds the joints at the URDF limits (the sandbox's end stops).
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/iiwa14/k5_lemniscate_joint_limits.yaml [--solver hqp|weighted]
name: k5_lemniscate_joint_limits
controller: k5_joint_limits_controller.yaml
duration: 16
gravity: true
ee_frame: iiwa_link_ee
timeline:
  - at: 0
    trajectory: {task: end_effector, type: lemniscate, center: [0.2, 0.0, 0.55], amplitude: [0.3, 0, 0.1], period: 4.0}
