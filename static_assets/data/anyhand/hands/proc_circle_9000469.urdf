<?xml version="1.0"?>
<robot name="proc_circle_9000469">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.002393 -0.011229 -0.008802" rpy="-2.225767 0.048211 -2.968606"/><geometry><box size="0.095241 0.095241 0.028935"/></geometry></visual>
    <collision><origin xyz="0.002393 -0.011229 -0.008802" rpy="-2.225767 0.048211 -2.968606"/><geometry><box size="0.095241 0.095241 0.028935"/></geometry></collision>
    <inertial><origin xyz="0.002393 -0.011229 -0.008802"/><mass value="0.30000"/><inertia ixx="2.7213e-04" ixy="0" ixz="0" iyy="2.7213e-04" iyz="0" izz="2.7213e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.010739 -0.014457 0.013218" rpy="-0.626071 0.752208 -1.745618"/><geometry><box size="0.017393 0.017393 0.044679"/></geometry></visual>
    <collision><origin xyz="0.010739 -0.014457 0.013218" rpy="-0.626071 0.752208 -1.745618"/><geometry><box size="0.017393 0.017393 0.044679"/></geometry></collision>
    <inertial><origin xyz="0.010739 -0.014457 0.013218"/><mass value="0.01000"/><inertia ixx="1.9962e-06" ixy="0" ixz="0" iyy="1.9962e-06" iyz="0" izz="1.9962e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.011986" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016001 0.016001 0.023973"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011986" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016001 0.016001 0.023973"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011986"/><mass value="0.01000"/><inertia ixx="5.7470e-07" ixy="0" ixz="0" iyy="5.7470e-07" iyz="0" izz="5.7470e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.049075" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008696" length="0.098150"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049075" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008696" length="0.098150"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049075"/><mass value="0.01000"/><inertia ixx="3.8533e-05" ixy="0" ixz="0" iyy="3.8533e-05" iyz="0" izz="3.8533e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 -0.000000 0.017293" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017393 0.017393 0.034587"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.017293" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017393 0.017393 0.034587"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.017293"/><mass value="0.01000"/><inertia ixx="1.1962e-06" ixy="0" ixz="0" iyy="1.1962e-06" iyz="0" izz="1.1962e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.006883 -0.010469 0.005842" rpy="-0.688822 0.991496 -1.766472"/><geometry><cylinder radius="0.008001" length="0.027648"/></geometry></visual>
    <collision><origin xyz="0.006883 -0.010469 0.005842" rpy="-0.688822 0.991496 -1.766472"/><geometry><cylinder radius="0.008001" length="0.027648"/></geometry></collision>
    <inertial><origin xyz="0.006883 -0.010469 0.005842"/><mass value="0.01000"/><inertia ixx="3.0577e-06" ixy="0" ixz="0" iyy="3.0577e-06" iyz="0" izz="3.0577e-06"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.014794" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017393 0.017393 0.029589"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014794" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.017393 0.017393 0.029589"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014794"/><mass value="0.01000"/><inertia ixx="8.7549e-07" ixy="0" ixz="0" iyy="8.7549e-07" iyz="0" izz="8.7549e-07"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.013875" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016001 0.016001 0.027751"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.013875" rpy="0.000000 0.000000 -0.000000"/><geometry><box size="0.016001 0.016001 0.027751"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.013875"/><mass value="0.01000"/><inertia ixx="7.7010e-07" ixy="0" ixz="0" iyy="7.7010e-07" iyz="0" izz="7.7010e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.002422 0.008917 -0.008424" rpy="2.960379 -0.816314 1.551930"/><geometry><box size="0.014610 0.014610 0.025007"/></geometry></visual>
    <collision><origin xyz="0.002422 0.008917 -0.008424" rpy="2.960379 -0.816314 1.551930"/><geometry><box size="0.014610 0.014610 0.025007"/></geometry></collision>
    <inertial><origin xyz="0.002422 0.008917 -0.008424"/><mass value="0.01000"/><inertia ixx="6.2537e-07" ixy="0" ixz="0" iyy="6.2537e-07" iyz="0" izz="6.2537e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="-0.000000 0.000000 0.034302" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017393 0.017393 0.068605"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.034302" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.017393 0.017393 0.068605"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.034302"/><mass value="0.01000"/><inertia ixx="4.7066e-06" ixy="0" ixz="0" iyy="4.7066e-06" iyz="0" izz="4.7066e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010852" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016001 0.016001 0.021705"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010852" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016001 0.016001 0.021705"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010852"/><mass value="0.01000"/><inertia ixx="4.7110e-07" ixy="0" ixz="0" iyy="4.7110e-07" iyz="0" izz="4.7110e-07"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="-0.000888 -0.004354 0.001134" rpy="1.318959 -0.123899 -0.169360"/><geometry><box size="0.014610 0.014610 0.009173"/></geometry></visual>
    <collision><origin xyz="-0.000888 -0.004354 0.001134" rpy="1.318959 -0.123899 -0.169360"/><geometry><box size="0.014610 0.014610 0.009173"/></geometry></collision>
    <inertial><origin xyz="-0.000888 -0.004354 0.001134"/><mass value="0.01000"/><inertia ixx="2.1345e-07" ixy="0" ixz="0" iyy="2.1345e-07" iyz="0" izz="2.1345e-07"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="-0.000000 0.000000 0.003696" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007392"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.003696" rpy="-0.000000 0.000000 -0.000000"/><geometry><sphere radius="0.007392"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.003696"/><mass value="0.00400"/><inertia ixx="8.7425e-08" ixy="0" ixz="0" iyy="8.7425e-08" iyz="0" izz="8.7425e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.009592 -0.039997 0.112771" rpy="2.136803 -0.943019 2.658381"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.027016 -0.043832 -0.001875" rpy="1.968467 -0.391189 -0.963814"/>
    <axis xyz="0.127002 0.719052 0.683253"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.021479 -0.028914 0.026436" rpy="-0.626071 0.752208 -1.745618"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.023973" rpy="-1.681138 -0.146252 1.715578"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.013617 -0.049340 -0.005895" rpy="2.117716 -0.605181 -0.349032"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.43631" upper="1.44473" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="-0.000000 -0.000000 0.098150" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="-0.021853 -0.024675 -0.039601" rpy="-2.490336 -0.693409 -2.240802"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-1.57830" upper="0.44047" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 -0.000000 0.034587" rpy="-1.061783 -0.521163 1.693838"/>
    <axis xyz="-0.106438 -0.536992 -0.836846"/>
    <limit lower="-0.15242" upper="1.35303" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.009977 -0.010111 -0.049527" rpy="-2.242187 0.185463 -3.075949"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81331" upper="0.37970" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.000000 0.000000 0.029589" rpy="0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.18134" upper="1.18751" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.000000 -0.000000 0.027751" rpy="2.327741 -0.194945 1.557625"/>
    <axis xyz="0.012921 0.684790 0.728626"/>
    <limit lower="0.04192" upper="1.25179" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.004844 0.017834 -0.016847" rpy="-2.451801 0.105519 -0.841344"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.037360 -0.020271 -0.029120" rpy="-2.992859 0.892908 2.091326"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.15518" upper="0.53482" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.068605" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.05244" upper="0.89117" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.000000 0.000000 0.021705" rpy="-1.316007 0.194819 -0.077514"/>
    <axis xyz="0.978137 -0.167259 0.123582"/>
    <limit lower="0.05832" upper="0.82544" effort="2" velocity="4"/>
    <mimic joint="f4_j2" multiplier="0.70697" offset="0.14540"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l3"/><child link="f4_pad"/>
    <origin xyz="-0.001776 -0.008709 0.002268" rpy="1.318959 -0.123899 -0.169360"/>
  </joint>
</robot>
