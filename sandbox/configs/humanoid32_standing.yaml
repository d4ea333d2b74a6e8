# humanoid32 standing on both feet: two planar contacts with friction cones and
# CoP constraints, a horizontal CoM task above the hands, head orientation and
# posture. Run:  build/bin/hierarch solve sandbox/configs/humanoid32_standing.yaml
robot:
  urdf: ../models/humanoid32.urdf
  base: floating
control_period: 0.001

initial_state:
  base_pose: [0, 0, 0.62, 0, 0, 0, 1]     # soles on the ground plane z = 0

tasks:
  - name: com
    type: com
    horizontal: true
    target: [0.0, 0.0]
    kp: 30
    kd: 12
    weight: 1.0
  - name: left_hand
    type: cartesian
    frame: l_hand
    mode: position
    kp: 30
    kd: 12
    weight: 0.1
  - name: right_hand
    type: cartesian
    frame: r_hand
    mode: position
    kp: 30
    kd: 12
    weight: 0.1
  - name: head
    type: cartesian
    frame: head
    mode: orientation
    target: [0, 0, 0, 1]
    kp: 20
    kd: 9
    weight: 0.01
  - name: posture
    type: posture
    kp: 10
    kd: 6
    weight: 0.001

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
  - name: left_friction
    type: friction-cone
    contact: left_foot
    mu: 0.6
    facets: 4
  - name: right_friction
    type: friction-cone
    contact: right_foot
    mu: 0.6
    facets: 4
  - name: left_cop
    type: cop
    contact: left_foot
    x: [-0.07, 0.07]
    y: [-0.03, 0.03]
  - name: right_cop
    type: cop
    contact: right_foot
    x: [-0.07, 0.07]
    y: [-0.03, 0.03]
  - name: torques
    type: torque-limits

levels: [[com], [left_hand, right_hand], [head], [posture]]
solver:
  type: weighted
  weighted:
    regularization: 1.0e-6

qp:
  type: active-set
