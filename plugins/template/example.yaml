# A KUKA LWR4 controller using the template's task. Run it with the plugin on
# the search path, from the Hierarch source tree:
#   HIERARCH_PLUGIN_PATH=<template build dir> build/bin/hierarch solve plugins/template/example.yaml
robot:
  urdf: ../../sandbox/models/kuka_lwr4.urdf   # relative to this file
  base: fixed
control_period: 0.001

tasks:
  - name: end_effector
    type: cartesian
    frame: lwr_ee
    mode: position
    target: [0.45, 0.15, 0.55]
    kp: 30
    kd: 20
  - name: centering           # the plugin's task
    type: joint-centering
    joints: [lwr_joint_2, lwr_joint_4, lwr_joint_6]
    fraction: 0.5
    normalize: true
    kp: 10
    weight: 0.01

constraints:
  - name: dynamics
    type: equation-of-motion
  - name: joint_positions
    type: joint-position-limits

levels: [[end_effector], [centering]]
solver:
  type: weighted
  weighted:
    regularization: 1.0e-6

qp:
  type: active-set
