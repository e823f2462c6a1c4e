<?xml version="1.0"?>
<robot name="proc_row_9000450">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.052651" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.099965 0.033665 0.105301"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.052651" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.099965 0.033665 0.105301"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.052651"/><mass value="0.30000"/><inertia ixx="3.3265e-04" ixy="0" ixz="0" iyy="3.3265e-04" iyz="0" izz="3.3265e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.006654 -0.001100 0.001876" rpy="-0.797278 1.177188 2.468478"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.006654 -0.001100 0.001876" rpy="-0.797278 1.177188 2.468478"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.006654 -0.001100 0.001876"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010153"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010153"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0618e-07" ixy="0" ixz="0" iyy="2.0618e-07" iyz="0" izz="2.0618e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023770" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020307 0.020307 0.047539"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023770" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020307 0.020307 0.047539"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023770"/><mass value="0.01000"/><inertia ixx="2.2600e-06" ixy="0" ixz="0" iyy="2.2600e-06" iyz="0" izz="2.2600e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.010261" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009341" length="0.020521"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.010261" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009341" length="0.020521"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.010261"/><mass value="0.01000"/><inertia ixx="1.6845e-06" ixy="0" ixz="0" iyy="1.6845e-06" iyz="0" izz="1.6845e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004315" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008630"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004315" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008630"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004315"/><mass value="0.00400"/><inertia ixx="1.1917e-07" ixy="0" ixz="0" iyy="1.1917e-07" iyz="0" izz="1.1917e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.036879" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018461 0.018461 0.073759"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036879" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018461 0.018461 0.073759"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036879"/><mass value="0.01000"/><inertia ixx="5.4404e-06" ixy="0" ixz="0" iyy="5.4404e-06" iyz="0" izz="5.4404e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.003218 -0.001178 -0.001910" rpy="-2.317332 0.771580 -2.494768"/><geometry><sphere radius="0.007846"/></geometry></visual>
    <collision><origin xyz="0.003218 -0.001178 -0.001910" rpy="-2.317332 0.771580 -2.494768"/><geometry><sphere radius="0.007846"/></geometry></collision>
    <inertial><origin xyz="0.003218 -0.001178 -0.001910"/><mass value="0.00400"/><inertia ixx="9.8489e-08" ixy="0" ixz="0" iyy="9.8489e-08" iyz="0" izz="9.8489e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.055926 -0.054780 -0.045492" rpy="-2.853368 -0.010546 -1.082267"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.016832 0.031590" rpy="1.291894 0.081157 -1.876391"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="0.063765 -0.012921 0.025877" rpy="-0.432565 -0.857188 -2.721344"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-1.18396" upper="1.18396" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.07940" upper="0.06863" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.047539" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09706" upper="1.20345" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.04570" offset="0.02471"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.000000 0.000000 0.020521" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.011630 0.084451 0.018088" rpy="0.702975 1.143436 2.391561"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.66601" upper="0.11241" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.073759" rpy="-2.588682 -0.961835 -3.140152"/>
  </joint>
</robot>
