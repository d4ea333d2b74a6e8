# Controller of scenario K1 (k1_priority_switching.yaml): the KUKA LWR4 with
# three tasks — end effector (1), elbow (2), posture (3) — under GHC, with
# |qdot| <= 1 rad/s, |tau| <= 2 N m and an obstacle plane the end effector
# may not cross (min distance 0.02 m). Gravity is switched off by the scenario.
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
    target: [-0.2, 0.0, 0.3]     # behind the obstacle plane x = -0.4: unreachable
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
  # Viable joint limits (docs/constraints.md): without them joint 4 runs into
  # its URDF limit (-2.094 rad) and Bullet's end stop (max |qdot| 1.15 rad/s).
  # A braking acceleration |tau| <= 2 N m can give (5 rad/s^2; 20 is more than
  # they give: 8 steps infeasible under ghc) and a 0.01 rad margin keep it off
  # the stop (docs/results.md, K1). The one-period bound of the paper needs
  # decelerations these torques cannot give.
  - name: joint_limits
    type: joint-position-limits
    braking_acceleration: 5
    margin: 0.01
  - name: joint_velocities
    type: joint-velocity-limits
    limit: 1.0
  - name: torques
    type: torque-limits
    limit: 2.0
  - name: obstacle
    type: obstacle-plane        # keep lwr_ee on the side x <= -0.4 (n = -x), 0.02 m away
    frame: lwr_ee
    normal: [-1, 0, 0]
    offset: 0.4
    min_distance: 0.02
    influence_distance: 0.15
    gain: 0.5

levels: [[elbow], [end_effector], [posture]]
solver:
  type: ghc
  ghc:
    # The GHC paper's omega_r = 0.01. In phase 2▷1▷3 the lower end-effector
    # task presses the end effector on the active obstacle row; the strict
    # cascade (under_active_bounds: strict, the default) keeps that from
    # trading the top elbow task's objective (docs/solvers.md, ghc). With the
    # paper's single QP (under_active_bounds: paper) omega_r had to be 1e-4
    # (sandbox/sweeps/k1_omega_r.yaml, docs/results.md K1).
    regularization: 0.01
