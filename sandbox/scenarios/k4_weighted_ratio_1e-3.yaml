# Scenario K4, weighted run with a weight ratio 1e-3 between consecutive levels
# (GHC paper §V.C.2: w1 = 1, w2 = 1e-3): k4_ghc_vs_weighted.yaml under the weighted
# solver (k4_weighted_controller.yaml). 3▷2▷1: posture 1, elbow 0.001, end effector
# 1e-06; ⇒ 2▷1▷3 over 2 s (cosine): elbow 1, end effector 0.001, posture 1e-06.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/k4_weighted_ratio_1e-3.yaml
name: k4_weighted_ratio_1e-3
controller: k4_weighted_controller.yaml
duration: 16
gravity: false
ee_frame: lwr_ee
timeline:
  - at: 0
    hierarchy: {name: "3▷2▷1", levels: [[posture], [elbow], [end_effector]], duration: 0,
                weights: {posture: 1, elbow: 0.001, end_effector: 1e-06}}
  - at: 8
    hierarchy: {name: "2▷1▷3", levels: [[elbow], [end_effector], [posture]], duration: 2,
                weights: {elbow: 1, end_effector: 0.001, posture: 1e-06}}
