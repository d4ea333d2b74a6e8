<?xml version="1.0"?>
<!--
  humanoid32: iCub-like humanoid, floating base, 32 revolute joints.  Hierarch sandbox model,
  see docs/models.md for sources and assumptions.
  SOLE RECTANGLES: each foot collision box is 0.14 m long (x) x 0.06 m wide (y) x 0.025 m thick;
  its bottom face is the sole.  Sole frames l_sole / r_sole are at the centre of that bottom face,
  x forward, y left, z up (parallel to the root frame at q = 0).
  SOLE FRAME OFFSETS: l_sole/r_sole = l_foot_link/r_foot_link origin (ankle axes) + (0.02, 0, -0.065) m;
  in the root frame at q = 0: l_sole = (0.02, 0.07, -0.62), r_sole = (0.02, -0.07, -0.62).
  Put the root at z = 0.62 m above the ground to stand with both soles on z = 0.
  Axes: x forward, y left, z up at the root; every link frame is parallel to the root frame at q = 0.
  Standing height at q = 0 (sole to top of head): 1.04 m.
  F/T SENSORS: the six *_ft links (massless) are in the chain: the elbow, the hip yaw and the sole
  frame hang from *_arm_ft, *_leg_ft and *_foot_ft (docs/models.md, docs/estimation.md).
-->
<robot name="humanoid32">
  <material name="h_white"><color rgba="0.9 0.9 0.9 1.0"/></material>
  <material name="h_dark"><color rgba="0.25 0.25 0.3 1.0"/></material>
  <material name="h_skin"><color rgba="0.95 0.8 0.65 1.0"/></material>
  <!-- pelvis / floating base -->
  <link name="root_link">
    <inertial>
      <origin xyz="-0.025 0 -0.044" rpy="0 0 0"/>
      <mass value="4.5823"/>
      <inertia ixx="0.0165344658333" ixy="0" ixz="0" iyy="0.0085918125" iyz="0" izz="0.0141287583333"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.09 0.17 0.12"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0 -0.04" rpy="0 0 0"/>
      <geometry><box size="0.09 0.17 0.12"/></geometry>
    </collision>
  </link>
  <joint name="torso_pitch" type="revolute">
    <parent link="root_link"/>
    <child link="torso_pitch_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349065850399" upper="1.2217304764" effort="40" velocity="10"/>
  </joint>
  <link name="torso_pitch_link">
    <inertial>
      <origin xyz="0 0 0.029" rpy="0 0 0"/>
      <mass value="0.6043"/>
      <inertia ixx="0.00018129" ixy="0" ixz="0" iyy="0.00018129" iyz="0" izz="0.000271935"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.015" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="torso_roll" type="revolute">
    <parent link="torso_pitch_link"/>
    <child link="torso_roll_link"/>
    <origin xyz="0 0 0.032" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.523598775598" upper="0.523598775598" effort="40" velocity="10"/>
  </joint>
  <link name="torso_roll_link">
    <inertial>
      <origin xyz="0 0 0.036" rpy="0 0 0"/>
      <mass value="0.3831"/>
      <inertia ixx="0.0001763537" ixy="0" ixz="0" iyy="0.0001763537" iyz="0" izz="0.00023464875"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.0215" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.043"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.0215" rpy="0 0 0"/>
      <geometry><cylinder radius="0.035" length="0.043"/></geometry>
    </collision>
  </link>
  <joint name="torso_yaw" type="revolute">
    <parent link="torso_roll_link"/>
    <child link="chest_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.872664625997" upper="0.872664625997" effort="40" velocity="10"/>
  </joint>
  <link name="chest_link">
    <inertial>
      <origin xyz="-0.042 0 0.073" rpy="0 0 0"/>
      <mass value="6.8742"/>
      <inertia ixx="0.031907745" ixy="0" ixz="0" iyy="0.028928925" iyz="0" izz="0.0194769"/>
    </inertial>
    <visual>
      <origin xyz="-0.01 0 0.058" rpy="0 0 0"/>
      <geometry><box size="0.12 0.14 0.19"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="-0.01 0 0.058" rpy="0 0 0"/>
      <geometry><box size="0.12 0.14 0.19"/></geometry>
    </collision>
  </link>
  <joint name="neck_pitch" type="revolute">
    <parent link="chest_link"/>
    <child link="neck_pitch_link"/>
    <origin xyz="0 0 0.173" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.698131700798" upper="0.383972435439" effort="10" velocity="10"/>
  </joint>
  <link name="neck_pitch_link">
    <inertial>
      <origin xyz="0.004 0 0.006" rpy="0 0 0"/>
      <mass value="0.1132"/>
      <inertia ixx="1.981e-05" ixy="0" ixz="0" iyy="1.981e-05" iyz="0" izz="2.264e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.03"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.005" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="neck_roll" type="revolute">
    <parent link="neck_pitch_link"/>
    <child link="neck_roll_link"/>
    <origin xyz="0 0 0.009" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349065850399" upper="0.349065850399" effort="10" velocity="10"/>
  </joint>
  <link name="neck_roll_link">
    <inertial>
      <origin xyz="0.012 0 0.0355" rpy="0 0 0"/>
      <mass value="0.1594"/>
      <inertia ixx="2.12533333333e-05" ixy="0" ixz="0" iyy="2.12533333333e-05" iyz="0" izz="3.188e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.02"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.02"/></geometry>
    </collision>
  </link>
  <joint name="neck_yaw" type="revolute">
    <parent link="neck_roll_link"/>
    <child link="head_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.872664625997" upper="0.872664625997" effort="10" velocity="10"/>
  </joint>
  <link name="head_link">
    <inertial>
      <origin xyz="0.003 0 0.0915" rpy="0 0 0"/>
      <mass value="1.3562"/>
      <inertia ixx="0.00305145" ixy="0" ixz="0" iyy="0.00305145" iyz="0" izz="0.00305145"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.081" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.081" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
    </collision>
  </link>
  <!-- head: centre of the head sphere -->
  <joint name="head_frame_joint" type="fixed">
    <parent link="head_link"/>
    <child link="head"/>
    <origin xyz="0 0 0.081" rpy="0 0 0"/>
  </joint>
  <link name="head"/>
  <!-- left arm -->
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="chest_link"/>
    <child link="l_shoulder_pitch_link"/>
    <origin xyz="0 0.12 0.093" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.66678943565" upper="0.174532925199" effort="20" velocity="10"/>
  </joint>
  <link name="l_shoulder_pitch_link">
    <inertial>
      <origin xyz="-0.006 0.0016 -0.0002" rpy="0 0 0"/>
      <mass value="0.1034"/>
      <inertia ixx="2.99429166667e-05" ixy="0" ixz="0" iyy="3.23125e-05" iyz="0" izz="2.99429166667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.03 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 -0.03 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_pitch_link"/>
    <child link="l_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.80648943721" effort="20" velocity="10"/>
  </joint>
  <link name="l_shoulder_roll_link">
    <inertial>
      <origin xyz="-0.012 0.0035 -0.0159" rpy="0 0 0"/>
      <mass value="0.2144"/>
      <inertia ixx="7.7184e-05" ixy="0" ixz="0" iyy="7.7184e-05" iyz="0" izz="7.7184e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="l_shoulder_roll_link"/>
    <child link="l_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-0.645771823238" upper="1.3962634016" effort="20" velocity="10"/>
  </joint>
  <link name="l_upper_arm_link">
    <inertial>
      <origin xyz="0.0084 0.0001 -0.091" rpy="0 0 0"/>
      <mass value="0.9946"/>
      <inertia ixx="0.00119509478333" ixy="0" ixz="0" iyy="0.00119509478333" iyz="0" izz="0.0003108125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.112"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.112"/></geometry>
    </collision>
  </link>
  <!-- F/T sensor frame in the upper arm, 0.08 m below the shoulder centre -->
  <joint name="l_arm_ft_joint" type="fixed">
    <parent link="l_upper_arm_link"/>
    <child link="l_arm_ft"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="l_arm_ft"/>
  <joint name="l_elbow" type="revolute">
    <parent link="l_arm_ft"/>
    <child link="l_elbow_link"/>
    <origin xyz="0 0 -0.079" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.85004900711" effort="20" velocity="10"/>
  </joint>
  <link name="l_elbow_link">
    <inertial>
      <origin xyz="0.0088 -0.0037 -0.0056" rpy="0 0 0"/>
      <mass value="0.2411"/>
      <inertia ixx="6.0275e-05" ixy="0" ixz="0" iyy="6.0275e-05" iyz="0" izz="6.0275e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="l_wrist_prosup" type="revolute">
    <parent link="l_elbow_link"/>
    <child link="l_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.0471975512" upper="1.0471975512" effort="5" velocity="10"/>
  </joint>
  <link name="l_forearm_link">
    <inertial>
      <origin xyz="-0.0053 -0.0007 -0.0765" rpy="0 0 0"/>
      <mass value="0.5719"/>
      <inertia ixx="0.000526910533333" ixy="0" ixz="0" iyy="0.000526910533333" iyz="0" izz="0.0001383998"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.079" rpy="0 0 0"/>
      <geometry><cylinder radius="0.022" length="0.098"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.079" rpy="0 0 0"/>
      <geometry><cylinder radius="0.022" length="0.098"/></geometry>
    </collision>
  </link>
  <!-- mid forearm (contact-sensing frame) -->
  <joint name="l_forearm_frame_joint" type="fixed">
    <parent link="l_forearm_link"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.0715" rpy="0 0 0"/>
  </joint>
  <link name="l_forearm"/>
  <!-- the bottom of the forearm cylinder below l_forearm (radius 0.022 along the link's -x, which
       points down with the forearm held forward and level): a contact point that turns with the
       wrist pronation, as the cylinder's line contact on a table does -->
  <joint name="l_forearm_bottom_joint" type="fixed">
    <parent link="l_forearm_link"/>
    <child link="l_forearm_bottom"/>
    <origin xyz="-0.022 0 -0.0715" rpy="0 0 0"/>
  </joint>
  <link name="l_forearm_bottom"/>
  <joint name="l_wrist_pitch" type="revolute">
    <parent link="l_forearm_link"/>
    <child link="l_wrist_pitch_link"/>
    <origin xyz="0 0 -0.143" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-1.3962634016" upper="0.436332312999" effort="5" velocity="10"/>
  </joint>
  <link name="l_wrist_pitch_link">
    <inertial>
      <origin xyz="0.0021 -0.0012 0.0003" rpy="0 0 0"/>
      <mass value="0.0326"/>
      <inertia ixx="2.934e-06" ixy="0" ixz="0" iyy="2.934e-06" iyz="0" izz="2.934e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>
  <joint name="l_wrist_yaw" type="revolute">
    <parent link="l_wrist_pitch_link"/>
    <child link="l_hand_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349065850399" upper="0.436332312999" effort="5" velocity="10"/>
  </joint>
  <link name="l_hand_link">
    <inertial>
      <origin xyz="0.0054 -0.0139 -0.068" rpy="0 0 0"/>
      <mass value="0.2232"/>
      <inertia ixx="0.0002418" ixy="0" ixz="0" iyy="0.00029202" iyz="0" izz="8.37e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.06 0.03 0.11"/></geometry>
      <material name="h_skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.06 0.03 0.11"/></geometry>
    </collision>
  </link>
  <!-- palm centre, 0.06 m below the wrist axes -->
  <joint name="l_hand_frame_joint" type="fixed">
    <parent link="l_hand_link"/>
    <child link="l_hand"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </joint>
  <link name="l_hand"/>
  <!-- right arm -->
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="chest_link"/>
    <child link="r_shoulder_pitch_link"/>
    <origin xyz="0 -0.12 0.093" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.66678943565" upper="0.174532925199" effort="20" velocity="10"/>
  </joint>
  <link name="r_shoulder_pitch_link">
    <inertial>
      <origin xyz="-0.006 -0.0016 -0.0002" rpy="0 0 0"/>
      <mass value="0.1034"/>
      <inertia ixx="2.99429166667e-05" ixy="0" ixz="0" iyy="3.23125e-05" iyz="0" izz="2.99429166667e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0.03 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0.03 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_pitch_link"/>
    <child link="r_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="2.80648943721" effort="20" velocity="10"/>
  </joint>
  <link name="r_shoulder_roll_link">
    <inertial>
      <origin xyz="-0.012 -0.0035 -0.0159" rpy="0 0 0"/>
      <mass value="0.2144"/>
      <inertia ixx="7.7184e-05" ixy="0" ixz="0" iyy="7.7184e-05" iyz="0" izz="7.7184e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="r_shoulder_roll_link"/>
    <child link="r_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.645771823238" upper="1.3962634016" effort="20" velocity="10"/>
  </joint>
  <link name="r_upper_arm_link">
    <inertial>
      <origin xyz="0.0084 -0.0001 -0.091" rpy="0 0 0"/>
      <mass value="0.9946"/>
      <inertia ixx="0.00119509478333" ixy="0" ixz="0" iyy="0.00119509478333" iyz="0" izz="0.0003108125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.112"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.091" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.112"/></geometry>
    </collision>
  </link>
  <!-- F/T sensor frame in the upper arm, 0.08 m below the shoulder centre -->
  <joint name="r_arm_ft_joint" type="fixed">
    <parent link="r_upper_arm_link"/>
    <child link="r_arm_ft"/>
    <origin xyz="0 0 -0.08" rpy="0 0 0"/>
  </joint>
  <link name="r_arm_ft"/>
  <joint name="r_elbow" type="revolute">
    <parent link="r_arm_ft"/>
    <child link="r_elbow_link"/>
    <origin xyz="0 0 -0.079" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="1.85004900711" effort="20" velocity="10"/>
  </joint>
  <link name="r_elbow_link">
    <inertial>
      <origin xyz="0.0088 0.0037 -0.0056" rpy="0 0 0"/>
      <mass value="0.2411"/>
      <inertia ixx="6.0275e-05" ixy="0" ixz="0" iyy="6.0275e-05" iyz="0" izz="6.0275e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="r_wrist_prosup" type="revolute">
    <parent link="r_elbow_link"/>
    <child link="r_forearm_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0471975512" upper="1.0471975512" effort="5" velocity="10"/>
  </joint>
  <link name="r_forearm_link">
    <inertial>
      <origin xyz="-0.0053 0.0007 -0.0765" rpy="0 0 0"/>
      <mass value="0.5719"/>
      <inertia ixx="0.000526910533333" ixy="0" ixz="0" iyy="0.000526910533333" iyz="0" izz="0.0001383998"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.079" rpy="0 0 0"/>
      <geometry><cylinder radius="0.022" length="0.098"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.079" rpy="0 0 0"/>
      <geometry><cylinder radius="0.022" length="0.098"/></geometry>
    </collision>
  </link>
  <!-- mid forearm (contact-sensing frame) -->
  <joint name="r_forearm_frame_joint" type="fixed">
    <parent link="r_forearm_link"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.0715" rpy="0 0 0"/>
  </joint>
  <link name="r_forearm"/>
  <!-- the bottom of the forearm cylinder below r_forearm (radius 0.022 along the link's -x, which
       points down with the forearm held forward and level): a contact point that turns with the
       wrist pronation, as the cylinder's line contact on a table does -->
  <joint name="r_forearm_bottom_joint" type="fixed">
    <parent link="r_forearm_link"/>
    <child link="r_forearm_bottom"/>
    <origin xyz="-0.022 0 -0.0715" rpy="0 0 0"/>
  </joint>
  <link name="r_forearm_bottom"/>
  <joint name="r_wrist_pitch" type="revolute">
    <parent link="r_forearm_link"/>
    <child link="r_wrist_pitch_link"/>
    <origin xyz="0 0 -0.143" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.3962634016" upper="0.436332312999" effort="5" velocity="10"/>
  </joint>
  <link name="r_wrist_pitch_link">
    <inertial>
      <origin xyz="0.0021 0.0012 0.0003" rpy="0 0 0"/>
      <mass value="0.0326"/>
      <inertia ixx="2.934e-06" ixy="0" ixz="0" iyy="2.934e-06" iyz="0" izz="2.934e-06"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
    </collision>
  </link>
  <joint name="r_wrist_yaw" type="revolute">
    <parent link="r_wrist_pitch_link"/>
    <child link="r_hand_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.349065850399" upper="0.436332312999" effort="5" velocity="10"/>
  </joint>
  <link name="r_hand_link">
    <inertial>
      <origin xyz="0.0054 0.0139 -0.068" rpy="0 0 0"/>
      <mass value="0.2232"/>
      <inertia ixx="0.0002418" ixy="0" ixz="0" iyy="0.00029202" iyz="0" izz="8.37e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.06 0.03 0.11"/></geometry>
      <material name="h_skin"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.065" rpy="0 0 0"/>
      <geometry><box size="0.06 0.03 0.11"/></geometry>
    </collision>
  </link>
  <!-- palm centre, 0.06 m below the wrist axes -->
  <joint name="r_hand_frame_joint" type="fixed">
    <parent link="r_hand_link"/>
    <child link="r_hand"/>
    <origin xyz="0 0 -0.06" rpy="0 0 0"/>
  </joint>
  <link name="r_hand"/>
  <!-- left leg -->
  <joint name="l_hip_pitch" type="revolute">
    <parent link="root_link"/>
    <child link="l_hip_pitch_link"/>
    <origin xyz="0 0.07 -0.12" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.785398163397" upper="2.33874119767" effort="55.5" velocity="5.1"/>
  </joint>
  <link name="l_hip_pitch_link">
    <inertial>
      <origin xyz="0 -0.006 0" rpy="0 0 0"/>
      <mass value="0.8279"/>
      <inertia ixx="0.000239746041667" ixy="0" ixz="0" iyy="0.00025871875" iyz="0" izz="0.000239746041667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="l_hip_roll" type="revolute">
    <parent link="l_hip_pitch_link"/>
    <child link="l_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.349065850399" upper="2.09439510239" effort="37" velocity="7.64"/>
  </joint>
  <link name="l_hip_roll_link">
    <inertial>
      <origin xyz="0 0 -0.053" rpy="0 0 0"/>
      <mass value="0.4867"/>
      <inertia ixx="0.000288491425" ixy="0" ixz="0" iyy="0.000288491425" iyz="0" izz="0.0001907864"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0545" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.069"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0545" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.069"/></geometry>
    </collision>
  </link>
  <!-- F/T sensor frame at the top of the thigh, 0.074 m below the hip centre -->
  <joint name="l_leg_ft_joint" type="fixed">
    <parent link="l_hip_roll_link"/>
    <child link="l_leg_ft"/>
    <origin xyz="0 0 -0.074" rpy="0 0 0"/>
  </joint>
  <link name="l_leg_ft"/>
  <joint name="l_hip_yaw" type="revolute">
    <parent link="l_leg_ft"/>
    <child link="l_thigh_link"/>
    <origin xyz="0 0 -0.015" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.3962634016" upper="1.3962634016" effort="37" velocity="7.64"/>
  </joint>
  <link name="l_thigh_link">
    <inertial>
      <origin xyz="0.0034 0.0003 -0.0785" rpy="0 0 0"/>
      <mass value="1.6254"/>
      <inertia ixx="0.0044665992" ixy="0" ixz="0" iyy="0.0044665992" iyz="0" izz="0.00073143"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.038" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.174"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.038" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.174"/></geometry>
    </collision>
  </link>
  <joint name="l_knee" type="revolute">
    <parent link="l_thigh_link"/>
    <child link="l_shank_link"/>
    <origin xyz="0 0 -0.145" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.16420827247" upper="0.0698131700798" effort="37" velocity="7.64"/>
  </joint>
  <link name="l_shank_link">
    <inertial>
      <origin xyz="0.001 0.0037 -0.089" rpy="0 0 0"/>
      <mass value="1.325"/>
      <inertia ixx="0.00467636666667" ixy="0" ixz="0" iyy="0.00467636666667" iyz="0" izz="0.0005194"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.14"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_pitch" type="revolute">
    <parent link="l_shank_link"/>
    <child link="l_ankle_pitch_link"/>
    <origin xyz="0 0 -0.201" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.610865238198" upper="0.610865238198" effort="37" velocity="7.64"/>
  </joint>
  <link name="l_ankle_pitch_link">
    <inertial>
      <origin xyz="0.0152 0.0011 0.0001" rpy="0 0 0"/>
      <mass value="0.6121"/>
      <inertia ixx="0.000153025" ixy="0" ixz="0" iyy="0.000153025" iyz="0" izz="0.000153025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="l_ankle_roll" type="revolute">
    <parent link="l_ankle_pitch_link"/>
    <child link="l_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.436332312999" upper="0.436332312999" effort="37" velocity="7.64"/>
  </joint>
  <!-- foot: the bottom face of this box is the sole rectangle -->
  <link name="l_foot_link">
    <inertial>
      <origin xyz="0.0183 0.0034 -0.0508" rpy="0 0 0"/>
      <mass value="0.5832"/>
      <inertia ixx="0.000205335" ixy="0" ixz="0" iyy="0.000982935" iyz="0" izz="0.00112752"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.14 0.06 0.025"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.14 0.06 0.025"/></geometry>
    </collision>
  </link>
  <!-- F/T sensor frame between ankle and foot plate, 0.035 m above the sole -->
  <joint name="l_foot_ft_joint" type="fixed">
    <parent link="l_foot_link"/>
    <child link="l_foot_ft"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="l_foot_ft"/>
  <!-- sole frame: centre of the bottom face of the foot box, x forward, z up -->
  <joint name="l_sole_joint" type="fixed">
    <parent link="l_foot_ft"/>
    <child link="l_sole"/>
    <origin xyz="0.02 0 -0.035" rpy="0 0 0"/>
  </joint>
  <link name="l_sole"/>
  <!-- right leg -->
  <joint name="r_hip_pitch" type="revolute">
    <parent link="root_link"/>
    <child link="r_hip_pitch_link"/>
    <origin xyz="0 -0.07 -0.12" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-0.785398163397" upper="2.33874119767" effort="55.5" velocity="5.1"/>
  </joint>
  <link name="r_hip_pitch_link">
    <inertial>
      <origin xyz="0 0.006 0" rpy="0 0 0"/>
      <mass value="0.8279"/>
      <inertia ixx="0.000239746041667" ixy="0" ixz="0" iyy="0.00025871875" iyz="0" izz="0.000239746041667"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.57079632679 0 0"/>
      <geometry><cylinder radius="0.025" length="0.04"/></geometry>
    </collision>
  </link>
  <joint name="r_hip_roll" type="revolute">
    <parent link="r_hip_pitch_link"/>
    <child link="r_hip_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.349065850399" upper="2.09439510239" effort="37" velocity="7.64"/>
  </joint>
  <link name="r_hip_roll_link">
    <inertial>
      <origin xyz="0 0 -0.053" rpy="0 0 0"/>
      <mass value="0.4867"/>
      <inertia ixx="0.000288491425" ixy="0" ixz="0" iyy="0.000288491425" iyz="0" izz="0.0001907864"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.0545" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.069"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.0545" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.069"/></geometry>
    </collision>
  </link>
  <!-- F/T sensor frame at the top of the thigh, 0.074 m below the hip centre -->
  <joint name="r_leg_ft_joint" type="fixed">
    <parent link="r_hip_roll_link"/>
    <child link="r_leg_ft"/>
    <origin xyz="0 0 -0.074" rpy="0 0 0"/>
  </joint>
  <link name="r_leg_ft"/>
  <joint name="r_hip_yaw" type="revolute">
    <parent link="r_leg_ft"/>
    <child link="r_thigh_link"/>
    <origin xyz="0 0 -0.015" rpy="0 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.3962634016" upper="1.3962634016" effort="37" velocity="7.64"/>
  </joint>
  <link name="r_thigh_link">
    <inertial>
      <origin xyz="0.0034 -0.0003 -0.0785" rpy="0 0 0"/>
      <mass value="1.6254"/>
      <inertia ixx="0.0044665992" ixy="0" ixz="0" iyy="0.0044665992" iyz="0" izz="0.00073143"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.038" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.174"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.038" rpy="0 0 0"/>
      <geometry><cylinder radius="0.03" length="0.174"/></geometry>
    </collision>
  </link>
  <joint name="r_knee" type="revolute">
    <parent link="r_thigh_link"/>
    <child link="r_shank_link"/>
    <origin xyz="0 0 -0.145" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-2.16420827247" upper="0.0698131700798" effort="37" velocity="7.64"/>
  </joint>
  <link name="r_shank_link">
    <inertial>
      <origin xyz="0.001 -0.0037 -0.089" rpy="0 0 0"/>
      <mass value="1.325"/>
      <inertia ixx="0.00467636666667" ixy="0" ixz="0" iyy="0.00467636666667" iyz="0" izz="0.0005194"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
    <visual>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.14"/></geometry>
      <material name="h_white"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.028" length="0.14"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_pitch" type="revolute">
    <parent link="r_shank_link"/>
    <child link="r_ankle_pitch_link"/>
    <origin xyz="0 0 -0.201" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.610865238198" upper="0.610865238198" effort="37" velocity="7.64"/>
  </joint>
  <link name="r_ankle_pitch_link">
    <inertial>
      <origin xyz="0.0152 -0.0011 0.0001" rpy="0 0 0"/>
      <mass value="0.6121"/>
      <inertia ixx="0.000153025" ixy="0" ixz="0" iyy="0.000153025" iyz="0" izz="0.000153025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.025"/></geometry>
    </collision>
  </link>
  <joint name="r_ankle_roll" type="revolute">
    <parent link="r_ankle_pitch_link"/>
    <child link="r_foot_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="-0.436332312999" upper="0.436332312999" effort="37" velocity="7.64"/>
  </joint>
  <!-- foot: the bottom face of this box is the sole rectangle -->
  <link name="r_foot_link">
    <inertial>
      <origin xyz="0.0183 -0.0034 -0.0508" rpy="0 0 0"/>
      <mass value="0.5832"/>
      <inertia ixx="0.000205335" ixy="0" ixz="0" iyy="0.000982935" iyz="0" izz="0.00112752"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.14 0.06 0.025"/></geometry>
      <material name="h_dark"/>
    </visual>
    <collision>
      <origin xyz="0.02 0 -0.0525" rpy="0 0 0"/>
      <geometry><box size="0.14 0.06 0.025"/></geometry>
    </collision>
  </link>
  <!-- F/T sensor frame between ankle and foot plate, 0.035 m above the sole -->
  <joint name="r_foot_ft_joint" type="fixed">
    <parent link="r_foot_link"/>
    <child link="r_foot_ft"/>
    <origin xyz="0 0 -0.03" rpy="0 0 0"/>
  </joint>
  <link name="r_foot_ft"/>
  <!-- sole frame: centre of the bottom face of the foot box, x forward, z up -->
  <joint name="r_sole_joint" type="fixed">
    <parent link="r_foot_ft"/>
    <child link="r_sole"/>
    <origin xyz="0.02 0 -0.035" rpy="0 0 0"/>
  </joint>
  <link name="r_sole"/>
</robot>
