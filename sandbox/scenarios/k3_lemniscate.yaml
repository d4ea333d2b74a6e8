# Scenario K3-lemniscate — K3 (k3_ghc_vs_hqp.yaml) with the end effector on a
# lemniscate of period 2π s from t = 0 (GHC paper Fig. 12-14); ee kp 100 kd 20
# (k3_lemniscate_controller.yaml). Tasks 1 end effector, 2 elbow, 3 posture:
# elbow and posture targets fixed, kp 30 kd 20, |qdot| <= 1 rad/s,
# |tau| <= 2 N m, gravity off, no obstacle.
#
# Hierarchy sequence (phases of 12 s; 1 s cosine transitions: of the alphas
# under GHC, of the two hierarchies' solutions under HQP, level_switches: blend):
#   0-12  3▷2▷1
#   12-24 1▷2▷3
#   24-36 2▷1▷3
#   36-48 1▷3     (elbow deleted over 1 s: GHC alpha_22 0 -> 1; HQP blends it out)
#   48-60 1▷2▷3   (elbow inserted over 1 s: GHC alpha_22 1 -> 0; HQP blends it in, level 1)
# Phases of 12 s: with kp 30, kd 20 the slower pole of a fixed-target task is
# 10 - sqrt(70) = 1.63 /s, so 8 s phases (0.33 m of end-effector error at the
# switch) still ended in the transient (3e-6 m, docs/results.md K3).
# physics_substeps 20: Bullet integrates at 20 kHz under the 1 kHz controller
# (torques held over the period). At one Bullet step per period, its
# semi-implicit Euler adds a velocity bias of about a dt / 2 that the PD
# turns into a position error of ~kd a dt / (2 kp) (measured 1.4e-5 to 2.3e-5
# m on the lemniscate, 4.9e-6 m with fixed targets: docs/results.md K3).
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/k3_lemniscate.yaml --solver ghc|hqp
name: k3_lemniscate
controller: k3_lemniscate_controller.yaml
duration: 60
physics_substeps: 20
gravity: false
ee_frame: lwr_ee
timeline:
  - at: 0
    hierarchy: {name: "3▷2▷1", levels: [[posture], [elbow], [end_effector]], duration: 0}
  - at: 12
    hierarchy: {name: "1▷2▷3", levels: [[end_effector], [elbow], [posture]], duration: 1}
  - at: 24
    hierarchy: {name: "2▷1▷3", levels: [[elbow], [end_effector], [posture]], duration: 1}
  - at: 36
    hierarchy: {name: "1▷3", levels: [[end_effector], [elbow], [posture]], duration: 1}
  - at: 36
    delete: {task: elbow, duration: 1}
  - at: 48
    hierarchy: {name: "1▷2▷3 (elbow inserted)", levels: [[end_effector], [elbow], [posture]], duration: 1}
  - at: 48
    insert: {task: elbow, duration: 1}
  # x in [-0.75, -0.45], z in [0.225, 0.375] (a figure eight in the x-z plane), period 2π s
  - at: 0
    trajectory: {task: end_effector, type: lemniscate, center: [-0.6, 0.25, 0.3], amplitude: [0.15, 0, 0.15], period: 6.283185307179586}
