<?xml version="1.0"?>
<robot name="proc_row_9000070">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.040456" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062737 0.016823 0.080911"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.040456" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.062737 0.016823 0.080911"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.040456"/><mass value="0.30000"/><inertia ixx="1.9640e-04" ixy="0" ixz="0" iyy="1.9640e-04" iyz="0" izz="1.9640e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.013809 0.009225 -0.002084" rpy="1.977512 1.250632 -1.771658"/><geometry><cylinder radius="0.009332" length="0.033474"/></geometry></visual>
    <collision><origin xyz="-0.013809 0.009225 -0.002084" rpy="1.977512 1.250632 -1.771658"/><geometry><cylinder radius="0.009332" length="0.033474"/></geometry></collision>
    <inertial><origin xyz="-0.013809 0.009225 -0.002084"/><mass value="0.01000"/><inertia ixx="4.4820e-06" ixy="0" ixz="0" iyy="4.4820e-06" iyz="0" izz="4.4820e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.005786 -0.013023 -0.004900" rpy="2.850044 -1.224457 -0.843863"/><geometry><cylinder radius="0.008585" length="0.030139"/></geometry></visual>
    <collision><origin xyz="0.005786 -0.013023 -0.004900" rpy="2.850044 -1.224457 -0.843863"/><geometry><cylinder radius="0.008585" length="0.030139"/></geometry></collision>
    <inertial><origin xyz="0.005786 -0.013023 -0.004900"/><mass value="0.01000"/><inertia ixx="3.6335e-06" ixy="0" ixz="0" iyy="3.6335e-06" iyz="0" izz="3.6335e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.009696 0.004272 0.003788" rpy="-1.144228 -0.620525 -1.414160"/><geometry><sphere radius="0.011252"/></geometry></visual>
    <collision><origin xyz="0.009696 0.004272 0.003788" rpy="-1.144228 -0.620525 -1.414160"/><geometry><sphere radius="0.011252"/></geometry></collision>
    <inertial><origin xyz="0.009696 0.004272 0.003788"/><mass value="0.01000"/><inertia ixx="5.0644e-07" ixy="0" ixz="0" iyy="5.0644e-07" iyz="0" izz="5.0644e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008483"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008483"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.4393e-07" ixy="0" ixz="0" iyy="1.4393e-07" iyz="0" izz="1.4393e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.007230 -0.009965 -0.006457" rpy="-2.067597 0.226335 2.392849"/><geometry><box size="0.016966 0.016966 0.027803"/></geometry></visual>
    <collision><origin xyz="-0.007230 -0.009965 -0.006457" rpy="-2.067597 0.226335 2.392849"/><geometry><box size="0.016966 0.016966 0.027803"/></geometry></collision>
    <inertial><origin xyz="-0.007230 -0.009965 -0.006457"/><mass value="0.01000"/><inertia ixx="7.7303e-07" ixy="0" ixz="0" iyy="7.7303e-07" iyz="0" izz="7.7303e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012616" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007805" length="0.025231"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012616" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007805" length="0.025231"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012616"/><mass value="0.01000"/><inertia ixx="2.5465e-06" ixy="0" ixz="0" iyy="2.5465e-06" iyz="0" izz="2.5465e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.005042" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014252 0.014252 0.010085"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.005042" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014252 0.014252 0.010085"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.005042"/><mass value="0.01000"/><inertia ixx="2.0312e-07" ixy="0" ixz="0" iyy="2.0312e-07" iyz="0" izz="2.0312e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="-0.000000 0.000000 0.001887" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006447" length="0.003775"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.001887" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006447" length="0.003775"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.001887"/><mass value="0.01000"/><inertia ixx="1.6627e-07" ixy="0" ixz="0" iyy="1.6627e-07" iyz="0" izz="1.6627e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000835 0.000104 -0.003506" rpy="-3.068430 0.224071 -2.699009"/><geometry><sphere radius="0.007211"/></geometry></visual>
    <collision><origin xyz="0.000835 0.000104 -0.003506" rpy="-3.068430 0.224071 -2.699009"/><geometry><sphere radius="0.007211"/></geometry></collision>
    <inertial><origin xyz="0.000835 0.000104 -0.003506"/><mass value="0.00400"/><inertia ixx="8.3192e-08" ixy="0" ixz="0" iyy="8.3192e-08" iyz="0" izz="8.3192e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.009990 0.008887 0.020992" rpy="0.279082 0.156625 -1.393480"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.028074 -0.024664 0.028439" rpy="1.927656 -0.596280 0.438522"/>
    <axis xyz="0.062791 0.308396 0.949184"/>
    <limit lower="-0.96268" upper="0.05287" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.027618 0.018450 -0.004168" rpy="2.877607 0.547720 1.368106"/>
    <axis xyz="-0.225597 0.253648 -0.940622"/>
    <limit lower="-0.97553" upper="-0.01943" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.84299" offset="-0.11400"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.011572 -0.026047 -0.009799" rpy="-1.194400 0.113100 -1.651762"/>
    <axis xyz="0.126915 -0.803613 0.581462"/>
    <limit lower="0.15372" upper="1.21247" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.94408" offset="0.25363"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000000 0.001040 0.091395" rpy="0.000000 0.039273 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.21567" upper="0.21567" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.145741 0.546942 2.560361"/>
    <axis xyz="0.713862 -0.663357 0.224408"/>
    <limit lower="-0.55374" upper="0.07003" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.014460 -0.019929 -0.012914" rpy="-2.067597 0.226335 2.392849"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.73717" upper="0.05792" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="-0.000000 0.000000 0.025231" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.70792" upper="0.09657" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.000000 0.000000 0.010085" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.77462" upper="-0.08911" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.003775" rpy="3.111928 -0.233681 -2.703762"/>
  </joint>
</robot>
