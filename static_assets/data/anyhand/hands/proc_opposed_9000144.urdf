<?xml version="1.0"?>
<robot name="proc_opposed_9000144">
  <link name="palm">
    <visual><origin xyz="0.016198 0.004286 -0.008494" rpy="2.446128 -0.941014 1.060143"/><geometry><box size="0.048058 0.078569 0.037571"/></geometry></visual>
    <collision><origin xyz="0.016198 0.004286 -0.008494" rpy="2.446128 -0.941014 1.060143"/><geometry><box size="0.048058 0.078569 0.037571"/></geometry></collision>
    <inertial><origin xyz="0.016198 0.004286 -0.008494"/><mass value="0.30000"/><inertia ixx="1.8519e-04" ixy="0" ixz="0" iyy="1.8519e-04" iyz="0" izz="1.8519e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010672"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010672"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2778e-07" ixy="0" ixz="0" iyy="2.2778e-07" iyz="0" izz="2.2778e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.016953 0.000076 0.012599" rpy="0.737397 -0.633699 2.153006"/><geometry><cylinder radius="0.010672" length="0.042245"/></geometry></visual>
    <collision><origin xyz="0.016953 0.000076 0.012599" rpy="0.737397 -0.633699 2.153006"/><geometry><cylinder radius="0.010672" length="0.042245"/></geometry></collision>
    <inertial><origin xyz="0.016953 0.000076 0.012599"/><mass value="0.01000"/><inertia ixx="7.1384e-06" ixy="0" ixz="0" iyy="7.1384e-06" iyz="0" izz="7.1384e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.013280" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019636 0.019636 0.026561"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013280" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019636 0.019636 0.026561"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013280"/><mass value="0.01000"/><inertia ixx="7.0547e-07" ixy="0" ixz="0" iyy="7.0547e-07" iyz="0" izz="7.0547e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.735044 1.008476 2.186068"/><geometry><sphere radius="0.010672"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.735044 1.008476 2.186068"/><geometry><sphere radius="0.010672"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2778e-07" ixy="0" ixz="0" iyy="2.2778e-07" iyz="0" izz="2.2778e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.013045" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021344 0.021344 0.026090"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013045" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.021344 0.021344 0.026090"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013045"/><mass value="0.01000"/><inertia ixx="6.8071e-07" ixy="0" ixz="0" iyy="6.8071e-07" iyz="0" izz="6.8071e-07"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.010554" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019636 0.019636 0.021108"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.010554" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.019636 0.019636 0.021108"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.010554"/><mass value="0.01000"/><inertia ixx="4.4553e-07" ixy="0" ixz="0" iyy="4.4553e-07" iyz="0" izz="4.4553e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 0.000000 0.003621" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008964" length="0.007242"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003621" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008964" length="0.007242"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003621"/><mass value="0.01000"/><inertia ixx="3.2145e-07" ixy="0" ixz="0" iyy="3.2145e-07" iyz="0" izz="3.2145e-07"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 0.000000 0.003135" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008111"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.003135" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008111"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.003135"/><mass value="0.01000"/><inertia ixx="2.6313e-07" ixy="0" ixz="0" iyy="2.6313e-07" iyz="0" izz="2.6313e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010672"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010672"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.2778e-07" ixy="0" ixz="0" iyy="2.2778e-07" iyz="0" izz="2.2778e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.009482 0.012566 0.010334" rpy="-0.981434 0.159396 0.752136"/><geometry><box size="0.021344 0.021344 0.037662"/></geometry></visual>
    <collision><origin xyz="-0.009482 0.012566 0.010334" rpy="-0.981434 0.159396 0.752136"/><geometry><box size="0.021344 0.021344 0.037662"/></geometry></collision>
    <inertial><origin xyz="-0.009482 0.012566 0.010334"/><mass value="0.01000"/><inertia ixx="1.4184e-06" ixy="0" ixz="0" iyy="1.4184e-06" iyz="0" izz="1.4184e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.012677" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019636 0.019636 0.025353"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012677" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019636 0.019636 0.025353"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012677"/><mass value="0.01000"/><inertia ixx="6.4279e-07" ixy="0" ixz="0" iyy="6.4279e-07" iyz="0" izz="6.4279e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.011208" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017929 0.017929 0.022416"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011208" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017929 0.017929 0.022416"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011208"/><mass value="0.01000"/><inertia ixx="5.0246e-07" ixy="0" ixz="0" iyy="5.0246e-07" iyz="0" izz="5.0246e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.001846 -0.008231 0.001025" rpy="-0.680459 1.414957 -2.036557"/><geometry><box size="0.016221 0.016221 0.016994"/></geometry></visual>
    <collision><origin xyz="0.001846 -0.008231 0.001025" rpy="-0.680459 1.414957 -2.036557"/><geometry><box size="0.016221 0.016221 0.016994"/></geometry></collision>
    <inertial><origin xyz="0.001846 -0.008231 0.001025"/><mass value="0.01000"/><inertia ixx="2.8880e-07" ixy="0" ixz="0" iyy="2.8880e-07" iyz="0" izz="2.8880e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.000000 0.000000 0.004536" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009071"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004536" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009071"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004536"/><mass value="0.00400"/><inertia ixx="1.3166e-07" ixy="0" ixz="0" iyy="1.3166e-07" iyz="0" izz="1.3166e-07"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.050885 -0.013700 -0.020993" rpy="2.222041 -0.941014 1.060143"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.37282" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.006065 -0.931647 -2.408089"/>
    <axis xyz="-0.443109 0.673080 0.592130"/>
    <limit lower="-0.49915" upper="1.01083" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.033906 0.000153 0.025199" rpy="0.737397 -0.633699 2.153006"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04958" upper="1.52456" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.026561" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.056272 -0.004084 -0.005869" rpy="-3.124040 0.791144 1.930132"/>
    <axis xyz="-0.185414 -0.899560 -0.395492"/>
    <limit lower="-0.43681" upper="0.43681" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.735044 1.008476 2.186068"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.38403" upper="0.65215" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.026090" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15669" upper="0.52607" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.021108" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.14148" upper="0.47662" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 -0.000000 0.007242" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.41499" upper="0.23903" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="-0.89634" offset="0.06221"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.006270" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.033065 0.031818 -0.032007" rpy="-2.479777 0.941014 -2.081450"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.20290" upper="0.20290" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.882556 0.527666 -0.583615"/>
    <axis xyz="-0.720974 -0.674539 0.158721"/>
    <limit lower="-0.71114" upper="0.19104" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.018964 0.025132 0.020668" rpy="-0.981434 0.159396 0.752136"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.03251" upper="0.97597" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.025353" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.79056" upper="0.07502" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.000000 0.000000 0.022416" rpy="-1.446885 -0.219030 1.642268"/>
    <axis xyz="0.069705 0.138676 0.987882"/>
    <limit lower="-1.10876" upper="0.08562" effort="2" velocity="4"/>
    <mimic joint="f2_j3" multiplier="1.26432" offset="-0.05924"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="0.003693 -0.016461 0.002050" rpy="-0.680459 1.414957 -2.036557"/>
  </joint>
</robot>
