<?xml version="1.0"?>
<robot name="proc_jaw_9000007">
  <link name="post">
    <visual><origin xyz="-0.046070 -0.080464 -0.043836" rpy="2.437299 -0.975370 -1.292436"/><geometry><cylinder radius="0.014384" length="0.205119"/></geometry></visual>
    <collision><origin xyz="-0.046070 -0.080464 -0.043836" rpy="2.437299 -0.975370 -1.292436"/><geometry><cylinder radius="0.014384" length="0.205119"/></geometry></collision>
    <inertial><origin xyz="-0.046070 -0.080464 -0.043836"/><mass value="0.50000"/><inertia ixx="8.4148e-03" ixy="0" ixz="0" iyy="8.4148e-03" iyz="0" izz="8.4148e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.010153 -0.011876 0.001665" rpy="1.242233 1.236133 0.395839"/><geometry><box size="0.117429 0.059683 0.031426"/></geometry></visual>
    <collision><origin xyz="0.010153 -0.011876 0.001665" rpy="1.242233 1.236133 0.395839"/><geometry><box size="0.117429 0.059683 0.031426"/></geometry></collision>
    <inertial><origin xyz="0.010153 -0.011876 0.001665"/><mass value="0.30000"/><inertia ixx="4.1369e-04" ixy="0" ixz="0" iyy="4.1369e-04" iyz="0" izz="4.1369e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="0.000000 0.000000 0.030426" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017020 0.012550 0.060852"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.030426" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017020 0.012550 0.060852"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.030426"/><mass value="0.03000"/><inertia ixx="1.1109e-05" ixy="0" ixz="0" iyy="1.1109e-05" iyz="0" izz="1.1109e-05"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.021328 0.006969 -0.020550" rpy="-2.414558 0.441790 -1.703018"/><geometry><box size="0.017020 0.012550 0.060852"/></geometry></visual>
    <collision><origin xyz="0.021328 0.006969 -0.020550" rpy="-2.414558 0.441790 -1.703018"/><geometry><box size="0.017020 0.012550 0.060852"/></geometry></collision>
    <inertial><origin xyz="0.021328 0.006969 -0.020550"/><mass value="0.03000"/><inertia ixx="1.1109e-05" ixy="0" ixz="0" iyy="1.1109e-05" iyz="0" izz="1.1109e-05"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.950725 0.824462 -0.384296"/>
    <axis xyz="0.373565 0.593315 0.713041"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.845309 1.097998 -1.956836"/>
    <axis xyz="-0.130211 0.950240 0.283000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="-0.000573 0.000474 -0.001856" rpy="1.281881 0.542709 -2.813198"/>
  </joint>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="0.031836 -0.019959 -0.030483" rpy="-1.459053 0.316120 -2.399362"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="0.00000" upper="0.02764" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="0.010069 -0.029056 0.037357" rpy="3.006666 0.677579 -0.726137"/>
    <axis xyz="0.703161 -0.380201 0.600842"/>
    <limit lower="0.00000" upper="0.02764" effort="2" velocity="4"/>
  </joint>
</robot>
