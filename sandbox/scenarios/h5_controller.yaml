# Controller of scenario H5 (h5_pushes.yaml): humanoid32 balancing on both
# feet under chest pushes. The H2(a) controller's tasks (CoM, posture) with a
# push-recovery design (docs/results.md, H5):
#  * stance: knees bent by 0.4 rad, feet flat, pelvis upright, the CoM above
#    the sole centres (H2(a)'s upright stance has it 3.1 cm behind them, 4 cm
#    from the heels; straight knees are a singularity of the feet's chains);
#  * CoM gains from the linear inverted pendulum: omega = sqrt(g / h) with
#    h = 0.535 m, omega = 4.28 1/s; the DCM xi = c + cdot / omega regulated at
#    rate k_xi (xi_dot = -k_xi (xi - c*)) gives
#    cddot = -omega k_xi (c - c*) - (omega + k_xi) cdot, here k_xi = omega / 2:
#    kp = 9.16, kd = 6.42 (H2(a)'s kp 40, kd 13 is k_xi = 2 omega; the CoP it
#    asks for after a push of velocity v is kd v / omega^2, 0.71 v s against
#    0.35 v s here, the capture point itself being v / omega = 0.23 v s away);
#  * a centroidal angular-momentum task that damps (-2 L) one level below the
#    CoM: in the CoM's level hqp let the stance collapse within 0.25 s (under
#    weighted: weight 1e-2, below);
#  * contact bounds that leave room: friction pyramids at mu 0.5 (Bullet's
#    effective mu is 0.8 x 1.0 = 0.8), CoP rectangles 1 cm inside the soles,
#    a minimum normal force on each foot.
robot:
  urdf: ../models/humanoid32.urdf
  base: floating
control_period: 0.001

initial_state:
  base_pose: [0.031432, 0, 0.610219, 0, 0, 0, 1]     # soles flat on z = 0, centred at x = 0.02
  joints: {l_hip_pitch: 0.11084, l_knee: -0.4, l_ankle_pitch: -0.28916,
           r_hip_pitch: 0.11084, r_knee: -0.4, r_ankle_pitch: -0.28916}

tasks:
  - name: com
    type: com                  # 3-D, target: the initial CoM (hold)
    kp: 9.16
    kd: 6.42
  - name: posture
    type: posture              # target: the initial stance
    target: hold
    weight: 1.0e-3             # used by --solver weighted only (tsid: the levels)
    kp: 20
    kd: 9
  - name: angular_momentum
    type: momentum             # the angular rows only: hdot_k* = -kd k_G
    selection: [0, 0, 0, 1, 1, 1]
    kp: 0
    kd: 2
    # --solver weighted (tsid: its distribution's angular_momentum_gain). In
    # weighted's single QP this damping also acts on every motion that carries
    # angular momentum, the posture's return among them (the torso pitching
    # about the hips): at weight 1 against the posture's 1e-3 the stance did
    # not come back between pushes and drifted (docs/results.md, H5); at 1e-2
    # it is back before the next push. hqp and tsid scale a level's rows by
    # sqrt(weight) with relative tolerances, so a level of one task is
    # changed by it only to rounding; ghc reads the weights of wrench tasks only.
    weight: 1.0e-2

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
  - {name: left_friction, type: friction-cone, contact: left_foot, mu: 0.5, facets: 8, min_normal_force: 5}
  - {name: right_friction, type: friction-cone, contact: right_foot, mu: 0.5, facets: 8, min_normal_force: 5}
  - {name: left_cop, type: cop, contact: left_foot, x: [-0.06, 0.06], y: [-0.02, 0.02]}
  - {name: right_cop, type: cop, contact: right_foot, x: [-0.06, 0.06], y: [-0.02, 0.02]}
  - {name: torques, type: torque-limits}

levels: [[com], [angular_momentum], [posture]]
solver:
  type: tsid
  tsid:
    # tsid enforces no constraint rows: its own bounds, the same margins (its
    # 4-sided pyramid |f_x|, |f_y| <= 0.45 f_z allows 0.64 f_z on a diagonal,
    # below Bullet's 0.8), and the saturation: when a push asks for a CoP
    # beyond them, the closest admissible momentum rate, the angular rows
    # giving way first (weight 0.1: the hip strategy) instead of an infeasible step.
    force_distribution: min-torque
    friction: 0.45
    min_normal_force: 5
    contacts:
      left_foot: {cop_x: [-0.06, 0.06], cop_y: [-0.02, 0.02]}
      right_foot: {cop_x: [-0.06, 0.06], cop_y: [-0.02, 0.02]}
    saturation: {angular_weight: 0.1}
    angular_momentum_gain: 2.0
    moment_weight: 1.0e4
  weighted:
    wrench_regularization: 1.0e-12
