<?xml version="1.0"?>
<robot name="proc_row_9000091">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.044025" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021227" length="0.088051"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.044025" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.021227" length="0.088051"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.044025"/><mass value="0.50000"/><inertia ixx="1.5506e-03" ixy="0" ixz="0" iyy="1.5506e-03" iyz="0" izz="1.5506e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.003177 0.043095 0.014210" rpy="1.252333 0.068130 -3.090452"/><geometry><cylinder radius="0.033838" length="0.090977"/></geometry></visual>
    <collision><origin xyz="-0.003177 0.043095 0.014210" rpy="1.252333 0.068130 -3.090452"/><geometry><cylinder radius="0.033838" length="0.090977"/></geometry></collision>
    <inertial><origin xyz="-0.003177 0.043095 0.014210"/><mass value="0.30000"/><inertia ixx="9.9322e-04" ixy="0" ixz="0" iyy="9.9322e-04" iyz="0" izz="9.9322e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="-0.002765 -0.001394 0.002532" rpy="-0.865163 -0.219543 1.854387"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="-0.002765 -0.001394 0.002532" rpy="-0.865163 -0.219543 1.854387"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="-0.002765 -0.001394 0.002532"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.006577 -0.001308 0.002007" rpy="0.928608 1.071627 0.793473"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.006577 -0.001308 0.002007" rpy="0.928608 1.071627 0.793473"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.006577 -0.001308 0.002007"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.577187 -0.046598 1.749952"/><geometry><sphere radius="0.010101"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.577187 -0.046598 1.749952"/><geometry><sphere radius="0.010101"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.0405e-07" ixy="0" ixz="0" iyy="2.0405e-07" iyz="0" izz="2.0405e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.016138 -0.013351 -0.004412" rpy="2.081189 -1.135167 -1.349343"/><geometry><cylinder radius="0.010101" length="0.042809"/></geometry></visual>
    <collision><origin xyz="-0.016138 -0.013351 -0.004412" rpy="2.081189 -1.135167 -1.349343"/><geometry><cylinder radius="0.010101" length="0.042809"/></geometry></collision>
    <inertial><origin xyz="-0.016138 -0.013351 -0.004412"/><mass value="0.01000"/><inertia ixx="7.3305e-06" ixy="0" ixz="0" iyy="7.3305e-06" iyz="0" izz="7.3305e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.010583" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009293" length="0.021165"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010583" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009293" length="0.021165"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010583"/><mass value="0.01000"/><inertia ixx="1.7918e-06" ixy="0" ixz="0" iyy="1.7918e-06" iyz="0" izz="1.7918e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="0.008609 0.002870 0.001526" rpy="1.186930 -1.112081 2.240014"/><geometry><cylinder radius="0.008485" length="0.018404"/></geometry></visual>
    <collision><origin xyz="0.008609 0.002870 0.001526" rpy="1.186930 -1.112081 2.240014"/><geometry><cylinder radius="0.008485" length="0.018404"/></geometry></collision>
    <inertial><origin xyz="0.008609 0.002870 0.001526"/><mass value="0.01000"/><inertia ixx="1.3548e-06" ixy="0" ixz="0" iyy="1.3548e-06" iyz="0" izz="1.3548e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.002184 0.003642 0.000629" rpy="-1.415138 0.331758 -0.489078"/><geometry><sphere radius="0.008586"/></geometry></visual>
    <collision><origin xyz="0.002184 0.003642 0.000629" rpy="-1.415138 0.331758 -0.489078"/><geometry><sphere radius="0.008586"/></geometry></collision>
    <inertial><origin xyz="0.002184 0.003642 0.000629"/><mass value="0.00400"/><inertia ixx="1.1794e-07" ixy="0" ixz="0" iyy="1.1794e-07" iyz="0" izz="1.1794e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009183"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.009183"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.6864e-07" ixy="0" ixz="0" iyy="1.6864e-07" iyz="0" izz="1.6864e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.026654 -0.003946 -0.030110" rpy="-2.457992 0.279604 -2.044424"/><geometry><box size="0.018365 0.018365 0.080812"/></geometry></visual>
    <collision><origin xyz="0.026654 -0.003946 -0.030110" rpy="-2.457992 0.279604 -2.044424"/><geometry><box size="0.018365 0.018365 0.080812"/></geometry></collision>
    <inertial><origin xyz="0.026654 -0.003946 -0.030110"/><mass value="0.01000"/><inertia ixx="6.5306e-06" ixy="0" ixz="0" iyy="6.5306e-06" iyz="0" izz="6.5306e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.027293 -0.035838" rpy="-0.321907 0.048583 3.071618"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="-0.003549 0.015164 0.040588" rpy="-0.442493 0.441640 1.280295"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="-0.003549 0.015164 0.040588" rpy="-1.161515 -1.009890 -2.354575"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.089369 0.001878 0.001859" rpy="0.863042 0.914883 -1.273283"/>
    <axis xyz="-0.829118 -0.124320 -0.545077"/>
    <limit lower="-0.79339" upper="0.79339" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-1.922006 0.275815 0.289007"/>
    <axis xyz="-0.092687 0.411676 -0.906604"/>
    <limit lower="-0.92943" upper="-0.06046" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.032277 -0.026702 -0.008825" rpy="2.081189 -1.135167 -1.349343"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.07761" upper="0.60514" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.021165" rpy="1.082074 -1.209797 2.461833"/>
    <axis xyz="0.274699 -0.347288 -0.896622"/>
    <limit lower="-0.82539" upper="-0.03291" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l3"/><child link="th_pad"/>
    <origin xyz="0.017218 0.005739 0.003052" rpy="-2.930813 -0.842021 1.266160"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.042431 -0.061519 -0.040134" rpy="2.464837 1.095259 0.754354"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.36456" upper="0.36456" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.011273 -0.720361 -2.193606"/>
    <axis xyz="0.438404 0.855359 0.275975"/>
    <limit lower="-1.41482" upper="0.15851" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.053308 -0.007893 -0.060221" rpy="-2.457992 0.279604 -2.044424"/>
  </joint>
</robot>
