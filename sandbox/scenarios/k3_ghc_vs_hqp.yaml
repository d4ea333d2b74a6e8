# Scenario K3 — GHC vs HQP with fixed targets (GHC paper §V.C.1, Fig. 9-11,
# Table I). Tasks 1 end effector, 2 elbow, 3 posture (k3_controller.yaml):
# fixed, mutually incompatible targets, kp 30 kd 20, |qdot| <= 1 rad/s,
# |tau| <= 2 N m, gravity off, no obstacle.
#
# Hierarchy sequence (phases of 8 s; 1 s cosine transitions of the alphas
# under GHC; under HQP the levels change at the phase's start):
#   0-8   3▷2▷1
#   8-16  1▷2▷3
#   16-24 2▷1▷3
#   24-32 1▷3     (elbow deleted over 1 s: GHC alpha_22 0 -> 1; HQP: removed at 25 s)
#   32-40 1▷2▷3   (elbow inserted over 1 s: GHC alpha_22 1 -> 0; HQP: added at 33 s, level 1)
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/k3_ghc_vs_hqp.yaml --solver ghc|hqp
name: k3_ghc_vs_hqp
controller: k3_controller.yaml
duration: 40
gravity: false
ee_frame: lwr_ee
timeline:
  - at: 0
    hierarchy: {name: "3▷2▷1", levels: [[posture], [elbow], [end_effector]], duration: 0}
  - at: 8
    hierarchy: {name: "1▷2▷3", levels: [[end_effector], [elbow], [posture]], duration: 1}
  - at: 16
    hierarchy: {name: "2▷1▷3", levels: [[elbow], [end_effector], [posture]], duration: 1}
  - at: 24
    hierarchy: {name: "1▷3", levels: [[end_effector], [elbow], [posture]], duration: 1}
  - at: 24
    delete: {task: elbow, duration: 1}
  - at: 32
    hierarchy: {name: "1▷2▷3 (elbow inserted)", levels: [[end_effector], [elbow], [posture]], duration: 1}
  - at: 32
    insert: {task: elbow, duration: 1}
