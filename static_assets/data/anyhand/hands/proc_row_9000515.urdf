<?xml version="1.0"?>
<robot name="proc_row_9000515">
  <link name="post">
    <visual><origin xyz="-0.042900 -0.034437 -0.020576" rpy="-1.967923 -0.437635 2.423106"/><geometry><cylinder radius="0.015215" length="0.117469"/></geometry></visual>
    <collision><origin xyz="-0.042900 -0.034437 -0.020576" rpy="-1.967923 -0.437635 2.423106"/><geometry><cylinder radius="0.015215" length="0.117469"/></geometry></collision>
    <inertial><origin xyz="-0.042900 -0.034437 -0.020576"/><mass value="0.50000"/><inertia ixx="2.7598e-03" ixy="0" ixz="0" iyy="2.7598e-03" iyz="0" izz="2.7598e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.039095" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.099250 0.033254 0.078190"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039095" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.099250 0.033254 0.078190"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039095"/><mass value="0.30000"/><inertia ixx="2.9552e-04" ixy="0" ixz="0" iyy="2.9552e-04" iyz="0" izz="2.9552e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.004000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.004000"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.006938 -0.004957 -0.031854" rpy="2.932764 -0.158655 -1.591074"/><geometry><cylinder radius="0.010540" length="0.065951"/></geometry></visual>
    <collision><origin xyz="-0.006938 -0.004957 -0.031854" rpy="2.932764 -0.158655 -1.591074"/><geometry><cylinder radius="0.010540" length="0.065951"/></geometry></collision>
    <inertial><origin xyz="-0.006938 -0.004957 -0.031854"/><mass value="0.01000"/><inertia ixx="1.7398e-05" ixy="0" ixz="0" iyy="1.7398e-05" iyz="0" izz="1.7398e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.011167 -0.000056 -0.001914" rpy="-2.506359 1.359348 0.651041"/><geometry><sphere radius="0.011330"/></geometry></visual>
    <collision><origin xyz="-0.011167 -0.000056 -0.001914" rpy="-2.506359 1.359348 0.651041"/><geometry><sphere radius="0.011330"/></geometry></collision>
    <inertial><origin xyz="-0.011167 -0.000056 -0.001914"/><mass value="0.01000"/><inertia ixx="5.1350e-07" ixy="0" ixz="0" iyy="5.1350e-07" iyz="0" izz="5.1350e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.001371 0.004259 -0.000208" rpy="-1.618589 -0.238654 -0.300092"/><geometry><sphere radius="0.008959"/></geometry></visual>
    <collision><origin xyz="0.001371 0.004259 -0.000208" rpy="-1.618589 -0.238654 -0.300092"/><geometry><sphere radius="0.008959"/></geometry></collision>
    <inertial><origin xyz="0.001371 0.004259 -0.000208"/><mass value="0.00400"/><inertia ixx="1.2841e-07" ixy="0" ixz="0" iyy="1.2841e-07" iyz="0" izz="1.2841e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.119374 0.190304 -1.799054"/><geometry><sphere radius="0.009581"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="-1.119374 0.190304 -1.799054"/><geometry><sphere radius="0.009581"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.8361e-07" ixy="0" ixz="0" iyy="1.8361e-07" iyz="0" izz="1.8361e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.037895" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009581" length="0.075789"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.037895" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009581" length="0.075789"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.037895"/><mass value="0.01000"/><inertia ixx="2.2976e-05" ixy="0" ixz="0" iyy="2.2976e-05" iyz="0" izz="2.2976e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000000 0.000000 0.004072" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008144"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.004072" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.008144"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.004072"/><mass value="0.00400"/><inertia ixx="1.0613e-07" ixy="0" ixz="0" iyy="1.0613e-07" iyz="0" izz="1.0613e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009581"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009581"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8361e-07" ixy="0" ixz="0" iyy="1.8361e-07" iyz="0" izz="1.8361e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.010901 -0.052807 0.008138" rpy="1.203652 -1.142019 0.540048"/><geometry><box size="0.019163 0.019163 0.109062"/></geometry></visual>
    <collision><origin xyz="0.010901 -0.052807 0.008138" rpy="1.203652 -1.142019 0.540048"/><geometry><box size="0.019163 0.019163 0.109062"/></geometry></collision>
    <inertial><origin xyz="0.010901 -0.052807 0.008138"/><mass value="0.01000"/><inertia ixx="1.1895e-05" ixy="0" ixz="0" iyy="1.1895e-05" iyz="0" izz="1.1895e-05"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009581"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009581"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.8361e-07" ixy="0" ixz="0" iyy="1.8361e-07" iyz="0" izz="1.8361e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.024102" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009581" length="0.048203"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024102" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009581" length="0.048203"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024102"/><mass value="0.01000"/><inertia ixx="9.2942e-06" ixy="0" ixz="0" iyy="9.2942e-06" iyz="0" izz="9.2942e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 0.000000 0.013439" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008815" length="0.026877"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013439" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008815" length="0.026877"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013439"/><mass value="0.01000"/><inertia ixx="2.8895e-06" ixy="0" ixz="0" iyy="2.8895e-06" iyz="0" izz="2.8895e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.000000 0.000000 0.013301" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013301"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.013301" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.013301"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.013301"/><mass value="0.01000"/><inertia ixx="7.0762e-07" ixy="0" ixz="0" iyy="7.0762e-07" iyz="0" izz="7.0762e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.357547 -0.682343 -0.173476"/>
    <axis xyz="-0.333859 -0.909648 -0.247141"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.001736 -0.007245 0.029012" rpy="-2.499378 0.249729 -1.922553"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.016627 0.023457" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.041412 -0.038422 0.015298" rpy="-2.890163 -1.357835 1.087528"/>
    <axis xyz="-0.020022 -0.987238 0.157990"/>
    <limit lower="-0.13595" upper="1.61789" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.013876 -0.009914 -0.063708" rpy="-1.664663 -1.390863 -0.085442"/>
    <axis xyz="-0.166947 -0.127188 0.977728"/>
    <limit lower="-1.93883" upper="0.08804" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.09866" offset="-0.11132"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.022335 -0.000112 -0.003828" rpy="2.221369 1.400866 -2.558023"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.032439 -0.003687 0.089771" rpy="-0.616674 -1.022986 2.044599"/>
    <axis xyz="-0.463446 -0.067080 0.883583"/>
    <limit lower="-0.44383" upper="0.44383" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="-1.119374 0.190304 -1.799054"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.02407" upper="1.66674" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="0.000000 0.000000 0.075789" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 0.001809 0.089771" rpy="0.000000 -0.118957 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.34574" upper="0.34574" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-1.417889 -0.201269 -1.198306"/>
    <axis xyz="-0.356590 -0.213774 -0.909475"/>
    <limit lower="-1.26033" upper="-0.04808" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.032439 -0.001865 0.089771" rpy="0.000000 -0.074621 0.000000"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.43457" upper="0.43457" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93061" upper="0.14293" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.048203" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05181" upper="-0.07529" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.026877" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.34589" upper="1.26731" effort="2" velocity="4"/>
    <mimic joint="f2_j2" multiplier="-0.84117" offset="0.33255"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.026601" rpy="0.000000 0.000000 0.000000"/>
  </joint>
</robot>
