<?xml version="1.0"?>
<robot name="proc_circle_9000477">
  <link name="post">
    <visual><origin xyz="0.102328 0.044903 0.046675" rpy="-0.049821 1.174619 0.359514"/><geometry><cylinder radius="0.023693" length="0.242205"/></geometry></visual>
    <collision><origin xyz="0.102328 0.044903 0.046675" rpy="-0.049821 1.174619 0.359514"/><geometry><cylinder radius="0.023693" length="0.242205"/></geometry></collision>
    <inertial><origin xyz="0.102328 0.044903 0.046675"/><mass value="0.50000"/><inertia ixx="1.1733e-02" ixy="0" ixz="0" iyy="1.1733e-02" iyz="0" izz="1.1733e-02"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017815" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.103743 0.103743 0.035630"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017815" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.103743 0.103743 0.035630"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017815"/><mass value="0.30000"/><inertia ixx="3.2288e-04" ixy="0" ixz="0" iyy="3.2288e-04" iyz="0" izz="3.2288e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="-0.001149 -0.000614 0.006878" rpy="-0.187269 0.001143 2.067715"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="-0.001149 -0.000614 0.006878" rpy="-0.187269 0.001143 2.067715"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="-0.001149 -0.000614 0.006878"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.001941 -0.024910 0.005808" rpy="1.331218 0.304077 -0.150777"/><geometry><cylinder radius="0.007699" length="0.051303"/></geometry></visual>
    <collision><origin xyz="-0.001941 -0.024910 0.005808" rpy="1.331218 0.304077 -0.150777"/><geometry><cylinder radius="0.007699" length="0.051303"/></geometry></collision>
    <inertial><origin xyz="-0.001941 -0.024910 0.005808"/><mass value="0.01000"/><inertia ixx="1.0528e-05" ixy="0" ixz="0" iyy="1.0528e-05" iyz="0" izz="1.0528e-05"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.022815" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014165 0.014165 0.045631"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022815" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014165 0.014165 0.045631"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022815"/><mass value="0.01000"/><inertia ixx="2.0821e-06" ixy="0" ixz="0" iyy="2.0821e-06" iyz="0" izz="2.0821e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003272" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006544"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003272" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006544"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003272"/><mass value="0.00400"/><inertia ixx="6.8513e-08" ixy="0" ixz="0" iyy="6.8513e-08" iyz="0" izz="6.8513e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.013905 -0.024086 -0.001978" rpy="-2.449699 1.478551 1.741232"/><geometry><box size="0.015397 0.015397 0.055763"/></geometry></visual>
    <collision><origin xyz="-0.013905 -0.024086 -0.001978" rpy="-2.449699 1.478551 1.741232"/><geometry><box size="0.015397 0.015397 0.055763"/></geometry></collision>
    <inertial><origin xyz="-0.013905 -0.024086 -0.001978"/><mass value="0.01000"/><inertia ixx="3.1095e-06" ixy="0" ixz="0" iyy="3.1095e-06" iyz="0" izz="3.1095e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012328" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007083" length="0.024656"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012328" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007083" length="0.024656"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012328"/><mass value="0.01000"/><inertia ixx="2.4317e-06" ixy="0" ixz="0" iyy="2.4317e-06" iyz="0" izz="2.4317e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.017997 -0.023974 0.036221" rpy="0.614810 0.339021 -1.084112"/><geometry><box size="0.015397 0.015397 0.094034"/></geometry></visual>
    <collision><origin xyz="-0.017997 -0.023974 0.036221" rpy="0.614810 0.339021 -1.084112"/><geometry><box size="0.015397 0.015397 0.094034"/></geometry></collision>
    <inertial><origin xyz="-0.017997 -0.023974 0.036221"/><mass value="0.01000"/><inertia ixx="8.8424e-06" ixy="0" ixz="0" iyy="8.8424e-06" iyz="0" izz="8.8424e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.022595" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007699" length="0.045191"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022595" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007699" length="0.045191"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022595"/><mass value="0.01000"/><inertia ixx="8.1689e-06" ixy="0" ixz="0" iyy="8.1689e-06" iyz="0" izz="8.1689e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.021394" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007083" length="0.042788"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021394" rpy="0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.007083" length="0.042788"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021394"/><mass value="0.01000"/><inertia ixx="7.3231e-06" ixy="0" ixz="0" iyy="7.3231e-06" iyz="0" izz="7.3231e-06"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="-0.001690 -0.000742 -0.000771" rpy="1.966532 -0.019219 -1.165314"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.052500 -0.164941 0.504395"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.009263 0.041928 -0.040842" rpy="1.590159 0.022895 2.766974"/>
    <axis xyz="0.943299 -0.143315 -0.299413"/>
    <limit lower="-0.31486" upper="1.55048" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.003882 -0.049820 0.011615" rpy="1.331218 0.304077 -0.150777"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.80420" upper="-0.04116" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-0.89154" offset="-0.37187"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="-0.000000 0.000000 0.045631" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.044584 -0.002832 -0.038938" rpy="1.651640 -0.747692 -0.293092"/>
    <axis xyz="-0.015624 0.090780 -0.995748"/>
    <limit lower="-0.28968" upper="0.97984" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.027809 -0.048172 -0.003955" rpy="-2.449699 1.478551 1.741232"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05193" upper="0.19337" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-0.90215" offset="-0.11797"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.002141 -0.033586 -0.048778" rpy="2.628223 -0.597960 -1.275840"/>
    <axis xyz="-0.441077 0.833578 0.332564"/>
    <limit lower="-1.11916" upper="0.28130" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="-0.029592 0.011398 -0.050063" rpy="-3.006225 0.117334 -1.751272"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.045191" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
</robot>
