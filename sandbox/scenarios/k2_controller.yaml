# Controller of scenario K2 (k2_contact_force.yaml), the GHC paper's
# experiment B (contact force control): the KUKA LWR4 pointing down above a
# horizontal table top (z = 0.40), tasks
#   elbow        (2) elbow position, target on its reachable sphere;
#   end_effector (1) 3-D position of lwr_ee, target 2 mm below the table top
#                    (so that contact is made; deleted on contact);
#   ee_xy            horizontal (world x, y) position of lwr_ee, same x, y
#                    (deleted at the start, inserted on contact);
#   posture      (3) the initial configuration;
#   force            the vertical contact force, a `wrench` task on the
#                    contact's local z (lwr_ee's z points down, out of the
#                    flange, so pressing on the table is f_z < 0: -10 N);
#                    GHC: outside the alphas (acts on the wrench block).
# Constraints: the point contact `tip` at lwr_ee, disabled until contact
# (its rows pin the wrench to 0; the scenario enables it on contact), its
# unilateral row and friction pyramid (normal -z, mu 0.5), |qdot| <= 1 rad/s,
# |tau| <= 10 N m. Not the 2 N m of K1/K3: 10 N on the table at 0.49 m from
# the base axis needs 4.9 N m at joint 2 and 3.7 N m at joint 4 (0.37 m
# lever); 10 N m leaves a 2x margin for the motion. Gravity off (scenario).
# kp 30 kd 20 as in the paper; GHC regularization 1e-4 as K1.
robot:
  urdf: ../models/kuka_lwr4.urdf
  base: fixed
control_period: 0.001

initial_state:
  # Joints 2, 4, 6 pitch the arm in the x-z plane: 0.3 + 1.6 + 1.2416 = pi,
  # lwr_ee points straight down at (-0.487, 0, 0.488).
  joints: {lwr_joint_2: 0.3, lwr_joint_4: -1.6, lwr_joint_6: 1.2416}

tasks:
  - name: elbow
    type: cartesian
    frame: lwr_elbow
    mode: position
    # 0.4 m from the shoulder (0, 0, 0.31): |(-0.10, 0.05, 0.38406)| = 0.4.
    target: [-0.10, 0.05, 0.69406]
    kp: 30
    kd: 20
  - name: end_effector
    type: cartesian
    frame: lwr_ee
    mode: position
    target: [-0.49, 0.0, 0.398]
    kp: 30
    kd: 20
  - name: ee_xy
    type: cartesian
    frame: lwr_ee
    mode: position
    selection: [1, 1, 0]
    target: [-0.49, 0.0, 0.398]
    kp: 30
    kd: 20
  - name: ee_down
    type: cartesian              # keeps lwr_ee pointing down (its initial orientation):
    frame: lwr_ee                # without it the tool tilts during 2▷1▷3 and the
    mode: orientation            # wrist sphere (lwr_link_6, r 0.06) hits the table first
    kp: 30
    kd: 20
  - name: posture
    type: posture
    target: [0, 0.3, 0, -1.6, 0, 1.2416, 0]
    kp: 30
    kd: 20
  - name: force
    type: wrench
    contact: tip
    component: normal
    target: [0]

constraints:
  - name: dynamics
    type: equation-of-motion
  - name: tip
    type: contact
    frame: lwr_ee
    contact_type: point
    enabled: false
    kd: 20                       # damps the approach velocity left at the impact
  - name: tip_unilateral
    type: unilateral
    contact: tip
    normal: -z
  - name: tip_friction
    type: friction-cone
    contact: tip
    mu: 0.5
    normal: -z
  - name: joint_velocities
    type: joint-velocity-limits
    limit: 1.0
  - name: torques
    type: torque-limits
    limit: 10.0

levels: [[elbow, ee_down], [end_effector, ee_xy, force], [posture]]
solver:
  type: ghc
  ghc:
    regularization: 1.0e-4
