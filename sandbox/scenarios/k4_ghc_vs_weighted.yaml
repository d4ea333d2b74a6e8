# Scenario K4 — GHC vs a weighting strategy (GHC paper §V.C.2, Fig. 15).
# Tasks 1 end effector, 2 elbow, 3 posture (k3_controller.yaml: fixed,
# incompatible targets, |qdot| <= 1, |tau| <= 2, gravity off).
# 3▷2▷1 (0-8 s) ⇒ 2▷1▷3 (8-16 s), GHC alphas changed by a 2 s cosine
# transition. k4_weighted_ratio_1e-1.yaml and k4_weighted_ratio_1e-3.yaml run
# the same sequence under the weighted solver, the weights changed over the
# same 2 s (cosine) instead of the alphas.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/k4_ghc_vs_weighted.yaml
name: k4_ghc_vs_weighted
controller: k3_controller.yaml
duration: 16
gravity: false
ee_frame: lwr_ee
timeline:
  - at: 0
    hierarchy: {name: "3▷2▷1", levels: [[posture], [elbow], [end_effector]], duration: 0}
  - at: 8
    hierarchy: {name: "2▷1▷3", levels: [[elbow], [end_effector], [posture]], duration: 2}
