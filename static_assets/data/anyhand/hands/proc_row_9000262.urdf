<?xml version="1.0"?>
<robot name="proc_row_9000262">
  <link name="palm">
    <visual><origin xyz="0.038618 0.026684 0.016819" rpy="1.226007 -0.064317 2.198523"/><geometry><cylinder radius="0.043005" length="0.099725"/></geometry></visual>
    <collision><origin xyz="0.038618 0.026684 0.016819" rpy="1.226007 -0.064317 2.198523"/><geometry><cylinder radius="0.043005" length="0.099725"/></geometry></collision>
    <inertial><origin xyz="0.038618 0.026684 0.016819"/><mass value="0.30000"/><inertia ixx="1.1934e-03" ixy="0" ixz="0" iyy="1.1934e-03" iyz="0" izz="1.1934e-03"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.015138" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017431 0.017431 0.030277"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015138" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017431 0.017431 0.030277"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015138"/><mass value="0.01000"/><inertia ixx="9.1669e-07" ixy="0" ixz="0" iyy="9.1669e-07" iyz="0" izz="9.1669e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.013480" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008018" length="0.026960"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013480" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008018" length="0.026960"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013480"/><mass value="0.01000"/><inertia ixx="2.9074e-06" ixy="0" ixz="0" iyy="2.9074e-06" iyz="0" izz="2.9074e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.001971 -0.010271 0.003147" rpy="-0.003908 -1.278491 1.385275"/><geometry><cylinder radius="0.007321" length="0.021843"/></geometry></visual>
    <collision><origin xyz="-0.001971 -0.010271 0.003147" rpy="-0.003908 -1.278491 1.385275"/><geometry><cylinder radius="0.007321" length="0.021843"/></geometry></collision>
    <inertial><origin xyz="-0.001971 -0.010271 0.003147"/><mass value="0.01000"/><inertia ixx="1.9084e-06" ixy="0" ixz="0" iyy="1.9084e-06" iyz="0" izz="1.9084e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.016274" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007923" length="0.032548"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016274" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007923" length="0.032548"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016274"/><mass value="0.01000"/><inertia ixx="4.2374e-06" ixy="0" ixz="0" iyy="4.2374e-06" iyz="0" izz="4.2374e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.014045 -0.006336 -0.001230" rpy="1.651544 0.166013 1.160362"/><geometry><cylinder radius="0.007289" length="0.030913"/></geometry></visual>
    <collision><origin xyz="0.014045 -0.006336 -0.001230" rpy="1.651544 0.166013 1.160362"/><geometry><cylinder radius="0.007289" length="0.030913"/></geometry></collision>
    <inertial><origin xyz="0.014045 -0.006336 -0.001230"/><mass value="0.01000"/><inertia ixx="3.8225e-06" ixy="0" ixz="0" iyy="3.8225e-06" iyz="0" izz="3.8225e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.013521" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006655" length="0.027043"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013521" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006655" length="0.027043"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013521"/><mass value="0.01000"/><inertia ixx="2.9252e-06" ixy="0" ixz="0" iyy="2.9252e-06" iyz="0" izz="2.9252e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.061816 0.000597 -0.047999" rpy="-2.653151 -0.768715 -1.320024"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.10167" upper="0.83791" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.030277" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.19548" upper="0.81056" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.026960" rpy="-1.273466 0.181469 -1.516729"/>
    <axis xyz="0.053154 0.283216 0.957582"/>
    <limit lower="-0.06444" upper="0.82922" effort="2" velocity="4"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.003942 -0.020541 0.006294" rpy="-0.003908 -1.278491 1.385275"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.086382 0.060198 0.031220" rpy="1.221631 -0.031216 2.290099"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15163" upper="0.81312" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.032548" rpy="-1.762475 -1.140019 0.341083"/>
    <axis xyz="-0.393522 -0.904341 0.165251"/>
    <limit lower="-0.77545" upper="0.07718" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.028089 -0.012672 -0.002459" rpy="1.651544 0.166013 1.160362"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.15856" upper="0.91908" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.027043" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
