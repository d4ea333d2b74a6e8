# Scenario H2a on the real iCub model (issue 6): ../h2a_com_sinusoid.yaml
# (Nori et al.: the CoM on a transverse sinusoid of 0.02 m at 0.15 Hz from
# t = 0.5 s, both feet on a floor with friction 1, tsid with the momentum
# force distribution) with iCubGenova04 from ../shared/models.
# iCubGenova04's collision geometry is meshes only (and the meshes are not
# shipped), which the sandbox skips: the two sole boxes below are the only
# colliders (docs/models.md: 0.16 x 0.072 m, centred 26.5 mm ahead of the
# sole frame and 5 mm outwards, bottom face on the sole frame's plane).
# `feet:` (the CoP margins) is the bottom face of the same box.
# Run:  build/bin/hierarch sandbox run sandbox/scenarios/icub/h2a_com_sinusoid.yaml
name: icub_h2a_com_sinusoid
controller: h2a_controller.yaml
duration: 20
gravity: true
scene:
  - {name: floor, type: plane, normal: [0, 0, 1], offset: 0, friction: 1.0}
robot_colliders:
  - {frame: l_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, 0.005, 0.01]}
  - {frame: r_sole, type: box, size: [0.16, 0.072, 0.02], pose: [0.0265, -0.005, 0.01]}
feet:
  - {frame: l_sole, size: [0.16, 0.072], center: [0.0265, 0.005]}
  - {frame: r_sole, size: [0.16, 0.072], center: [0.0265, -0.005]}
com_task: com
timeline:
  - at: 0.5
    trajectory: {task: com, type: sinusoid, amplitude: [0, 0.02, 0], period: 6.666666666666667}
