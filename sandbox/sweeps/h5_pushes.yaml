# docs/results.md, H5: 300 pushes in 10 simulated minutes per solver (long;
# not run by the session that shipped this file: results.md's H5 numbers come
# from `sandbox run --solver S`).
# Run:  build/bin/hierarch sandbox sweep sandbox/sweeps/h5_pushes.yaml
scenario: ../scenarios/h5_pushes.yaml
grid:
  controller.solver.type: [tsid, hqp, weighted, ghc]
metrics:
  - pushes_survived
  - pushes_judged
  - push_largest_survived_per_direction
  - push_smallest_not_survived
  - fell
  - failed_steps
