# Controller of scenarios K3 (k3_ghc_vs_hqp.yaml) and K4 (k4_ghc_vs_weighted.yaml):
# the KUKA LWR4, tasks end effector (1), elbow (2), posture (3) with fixed,
# mutually incompatible targets (the end-effector target is 0.65 m from the
# elbow target, the forearm reaches at most 0.468 m); kp 30 kd 20 (GHC paper
# §V); |qdot| <= 1 rad/s, |tau| <= 2 N m; no obstacle (GHC paper §V.C.1);
# gravity off (set by the scenarios). Solver GHC, regularization 0.01;
# `--solver hqp` runs the same file under HQP.
robot:
  urdf: ../models/kuka_lwr4.urdf
  base: fixed
control_period: 0.001

initial_state:
  joints: {lwr_joint_2: 0.6, lwr_joint_4: -1.2, lwr_joint_6: 0.5}

tasks:
  - name: end_effector
    type: cartesian
    frame: lwr_ee
    mode: position
    target: [-0.6, 0.25, 0.3]    # reachable (0.65 m from the shoulder), 0.65 m from the elbow target: incompatible
    kp: 30
    kd: 20
  - name: elbow
    type: cartesian
    frame: lwr_elbow
    mode: position
    # On the elbow's reachable sphere: the elbow is 0.4 m from the shoulder
    # (joint 2 at z = 0.31), |(-0.12, 0.05, 0.378286)| = 0.4000004.
    # (The former (0, 0, 0.65) is 0.34 m from the shoulder: unreachable, 0.06 m error.)
    target: [-0.12, 0.05, 0.688286]
    kp: 30
    kd: 20
  - name: posture
    type: posture                # all seven joints, target: the initial configuration
    target: [0, 0.6, 0, -1.2, 0, 0.5, 0]
    kp: 30
    kd: 20

constraints:
  - name: dynamics
    type: equation-of-motion
  # No joint-position-limits: its one-period bound needs decelerations that
  # |tau| <= 2 N m cannot give (the problem turns infeasible near a limit).
  - name: joint_velocities
    type: joint-velocity-limits
    limit: 1.0
  - name: torques
    type: torque-limits
    limit: 2.0

levels: [[posture], [elbow], [end_effector]]
# Under --solver hqp (GHC, K4's weighted ignore it): each level switch solves
# the new hierarchy for references steered from what the old one gives
# (intermediate desired values; docs/config.md "Run-time hierarchy").
level_switches: references
solver:
  type: ghc
  ghc:
    regularization: 0.01
  # Used by --solver hqp (issue 14 part 3, docs/results.md K3): the damped
  # directions of the second level (the wrist singularity) pulled toward a
  # joint-velocity damper and handed over to the posture near the rank
  # threshold; the directions a level does not see damped at 0.2 of its scale
  # without refinement, so that a torque-saturated top level does not whip
  # the light distal joints for a residual gain it barely sees (the top
  # errors stay <= 2.4e-6 m).
  hqp:
    singular_velocity_damping: 100
    singular_handover: 1000
    regularization: 0.2
    refinement_steps: 0
