# Scenario H5 — pushes (issue 14): humanoid32 balancing on both feet (its
# push-recovery controller h5_controller.yaml, the H2(a) tasks with a bent-knee
# stance, LIP gains, angular-momentum damping and contact margins: tsid
# saturated force distribution; also --solver hqp | weighted | ghc) under a
# seeded random sequence of horizontal pushes at the chest, one every 2 s, each 0.1 s long, its size uniform in
# [0.5, 8] N s and its direction uniform, the sizes in increasing order (so
# that a fall, which ends the useful part of a run, comes as late as it can),
# for 10 simulated minutes. Each push
# is judged over the 2 s after it (no fall, no step not solved as posed, no
# foot slip over 1 cm); metrics.json reports the largest impulse survived per
# direction (docs/results.md, H5). The tests run the first pushes, and 4 N s
# in each of the 8 directions (tests/sandbox/push_scenario_test.cpp).
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h5_pushes.yaml [--solver hqp|weighted|ghc] [--duration 20]
name: h5_pushes
controller: h5_controller.yaml
duration: 600
gravity: true
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
feet:
  - {frame: l_sole, size: [0.14, 0.06]}
  - {frame: r_sole, size: [0.14, 0.06]}
com_task: com
pushes:
  frame: chest_link
  duration: 0.1
  random: {start: 1.0, every: 2.0, impulse: [0.5, 8.0], seed: 1, order: increasing}
  judge: {window: 2.0, max_slip: 0.01, fall_height: 0.8}
