<?xml version="1.0"?>
<robot name="proc_row_9000383">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.052031" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080764 0.016276 0.104062"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052031" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.080764 0.016276 0.104062"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052031"/><mass value="0.30000"/><inertia ixx="3.2487e-04" ixy="0" ixz="0" iyy="3.2487e-04" iyz="0" izz="3.2487e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.002289 -0.000790 -0.006568" rpy="3.002610 0.325875 2.397349"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.002289 -0.000790 -0.006568" rpy="3.002610 0.325875 2.397349"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.002289 -0.000790 -0.006568"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.024141" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014570 0.014570 0.048283"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.024141" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014570 0.014570 0.048283"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.024141"/><mass value="0.01000"/><inertia ixx="2.3312e-06" ixy="0" ixz="0" iyy="2.3312e-06" iyz="0" izz="2.3312e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.011775" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013405 0.013405 0.023550"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011775" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.013405 0.013405 0.023550"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011775"/><mass value="0.01000"/><inertia ixx="5.5458e-07" ixy="0" ixz="0" iyy="5.5458e-07" iyz="0" izz="5.5458e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003096" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006192"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003096" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006192"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003096"/><mass value="0.00400"/><inertia ixx="6.1353e-08" ixy="0" ixz="0" iyy="6.1353e-08" iyz="0" izz="6.1353e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.032364" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006623" length="0.064728"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032364" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006623" length="0.064728"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032364"/><mass value="0.01000"/><inertia ixx="1.6759e-05" ixy="0" ixz="0" iyy="1.6759e-05" iyz="0" izz="1.6759e-05"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.105125 -0.087422 0.044387" rpy="0.078934 1.138883 2.848251"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.008138 0.031219" rpy="-1.742120 0.692235 2.702781"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="0.019823 -0.007421 0.044583" rpy="0.132807 0.133166 -0.681755"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.04207" upper="0.01804" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.048283" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08221" upper="1.54459" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.000000 0.000000 0.023550" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.055383 -0.060628 -0.000979" rpy="-1.730646 0.316433 2.331267"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.53168" upper="-0.01419" effort="2" velocity="4"/>
  </joint>
</robot>
