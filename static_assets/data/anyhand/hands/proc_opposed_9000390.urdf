<?xml version="1.0"?>
<robot name="proc_opposed_9000390">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.014277" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.087843 0.078984 0.028554"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014277" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.087843 0.078984 0.028554"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014277"/><mass value="0.30000"/><inertia ixx="2.3149e-04" ixy="0" ixz="0" iyy="2.3149e-04" iyz="0" izz="2.3149e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.020739" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010463" length="0.041477"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020739" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.010463" length="0.041477"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020739"/><mass value="0.01000"/><inertia ixx="6.8815e-06" ixy="0" ixz="0" iyy="6.8815e-06" iyz="0" izz="6.8815e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015712" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019252 0.019252 0.031424"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015712" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019252 0.019252 0.031424"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015712"/><mass value="0.01000"/><inertia ixx="9.8745e-07" ixy="0" ixz="0" iyy="9.8745e-07" iyz="0" izz="9.8745e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.012182 -0.004628 0.022080" rpy="0.119666 -0.520854 0.125989"/><geometry><box size="0.020926 0.020926 0.051278"/></geometry></visual>
    <collision><origin xyz="-0.012182 -0.004628 0.022080" rpy="0.119666 -0.520854 0.125989"/><geometry><box size="0.020926 0.020926 0.051278"/></geometry></collision>
    <inertial><origin xyz="-0.012182 -0.004628 0.022080"/><mass value="0.01000"/><inertia ixx="2.6295e-06" ixy="0" ixz="0" iyy="2.6295e-06" iyz="0" izz="2.6295e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.011173 0.000267 0.019843" rpy="0.128170 -0.498077 -0.287425"/><geometry><cylinder radius="0.009626" length="0.045549"/></geometry></visual>
    <collision><origin xyz="-0.011173 0.000267 0.019843" rpy="0.128170 -0.498077 -0.287425"/><geometry><cylinder radius="0.009626" length="0.045549"/></geometry></collision>
    <inertial><origin xyz="-0.011173 0.000267 0.019843"/><mass value="0.01000"/><inertia ixx="8.2987e-06" ixy="0" ixz="0" iyy="8.2987e-06" iyz="0" izz="8.2987e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.025728" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020926 0.020926 0.051457"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.025728" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020926 0.020926 0.051457"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.025728"/><mass value="0.01000"/><inertia ixx="2.6478e-06" ixy="0" ixz="0" iyy="2.6478e-06" iyz="0" izz="2.6478e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.009423" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009626"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009423" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009626"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009423"/><mass value="0.01000"/><inertia ixx="3.7064e-07" ixy="0" ixz="0" iyy="3.7064e-07" iyz="0" izz="3.7064e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.057921 -0.073005 0.102039" rpy="0.015166 0.220982 2.366618"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.029458 0.025029 0.041017" rpy="-0.068944 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.44871" upper="1.26723" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.041477" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.17995" upper="1.92125" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.16624" offset="0.39336"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.029458 0.025029 0.041017" rpy="-0.393240 0.452067 -0.295642"/>
    <axis xyz="0.860520 0.108993 0.497621"/>
    <limit lower="-0.38832" upper="1.21013" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.024365 -0.009257 0.044160" rpy="-0.013537 -0.019765 0.409400"/>
    <axis xyz="0.842464 -0.249042 0.477737"/>
    <limit lower="-0.05519" upper="1.17798" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="-0.022347 0.000535 0.039686" rpy="-1.937278 -0.348967 1.507633"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.000000 -0.025029 0.041017" rpy="-0.112590 -0.000000 3.141593"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.051457" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.018845" rpy="-2.229233 0.702493 2.445920"/>
  </joint>
</robot>
