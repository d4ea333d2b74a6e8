# Scenario H2a (issue 6; Nori et al., the double-support balancing
# experiment): humanoid32 standing on both feet on a floor with friction 1,
# the CoM on a transverse (y) sinusoid of 0.02 m at 0.15 Hz about its initial
# position, from t = 0.5 s. Solver tsid, force_distribution momentum
# (h2a_controller.yaml), 1 ms period, gravity on.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/h2a_com_sinusoid.yaml
name: h2a_com_sinusoid
controller: h2a_controller.yaml
duration: 20
gravity: true
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
feet:
  - {frame: l_sole, size: [0.14, 0.06]}
  - {frame: r_sole, size: [0.14, 0.06]}
com_task: com
timeline:
  - at: 0.5
    trajectory: {task: com, type: sinusoid, amplitude: [0, 0.02, 0], period: 6.666666666666667}
