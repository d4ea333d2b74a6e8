# Controller of scenario H2a (h2a_com_sinusoid.yaml); H3 (h3_controller_*.yaml)
# has the same tasks, in a leaning stance, with other force distributions: humanoid32 standing on
# both feet, balancing by force regulation (Nori et al.): the TSID solver fixes
# the two sole wrenches from a centroidal-momentum-rate reference
#   Hdot* = [m xdd_c*; -K_w L],  xdd_c* = the CoM task's PD acceleration,
# then resolves the posture in the null space of the contacts and of those
# wrenches. The wrenches are expressed at the sole centres (the centre of the
# 0.14 x 0.06 m rectangles, the middle of the segment of largest-inscribed-
# circle centres) = the l_sole / r_sole origins.
robot:
  urdf: ../models/humanoid32.urdf
  base: floating
control_period: 0.001

initial_state:
  base_pose: [0, 0, 0.62, 0, 0, 0, 1]     # soles on the ground plane z = 0

tasks:
  - name: com
    type: com                  # 3-D, target: the initial CoM (hold)
    kp: 40
    kd: 13
  - name: posture
    type: posture              # the initial (zero) configuration
    weight: 1.0e-3             # used by --solver weighted only (tsid: the levels)
    kp: 20
    kd: 9

constraints:
  - name: dynamics
    type: equation-of-motion
  - name: left_foot
    type: contact
    frame: l_sole
    contact_type: planar
  - name: right_foot
    type: contact
    frame: r_sole
    contact_type: planar

levels: [[com], [posture]]
solver:
  type: tsid
  tsid:
    force_distribution: momentum
    angular_momentum_gain: 2.0
    moment_weight: 1.0e4
  # Under --solver weighted (H5's solver comparison): with the posture at
  # weight 1 and w_w = w_r = 1e-6 the QP reached the active-set backend's
  # conditioning limit at t = 0.013 s and the robot fell; the posture's weight
  # 1e-3 (above) or this small wrench regularisation each avoid it
  # (docs/solvers.md, weighted).
  weighted:
    wrench_regularization: 1.0e-12
