<?xml version="1.0"?>
<robot name="proc_row_9000152">
  <link name="post">
    <visual><origin xyz="0.115590 -0.032122 0.002866" rpy="1.481120 -1.300810 1.386183"/><geometry><cylinder radius="0.018709" length="0.240009"/></geometry></visual>
    <collision><origin xyz="0.115590 -0.032122 0.002866" rpy="1.481120 -1.300810 1.386183"/><geometry><cylinder radius="0.018709" length="0.240009"/></geometry></collision>
    <inertial><origin xyz="0.115590 -0.032122 0.002866"/><mass value="0.50000"/><inertia ixx="1.1521e-02" ixy="0" ixz="0" iyy="1.1521e-02" iyz="0" izz="1.1521e-02"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="palm">
    <visual><origin xyz="0.006051 0.023157 -0.031390" rpy="2.788380 -0.559488 1.922340"/><geometry><cylinder radius="0.044454" length="0.078949"/></geometry></visual>
    <collision><origin xyz="0.006051 0.023157 -0.031390" rpy="2.788380 -0.559488 1.922340"/><geometry><cylinder radius="0.044454" length="0.078949"/></geometry></collision>
    <inertial><origin xyz="0.006051 0.023157 -0.031390"/><mass value="0.30000"/><inertia ixx="7.4795e-04" ixy="0" ixz="0" iyy="7.4795e-04" iyz="0" izz="7.4795e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.006953 0.021494 -0.012440" rpy="-2.750413 -1.021842 0.807616"/><geometry><cylinder radius="0.010791" length="0.051579"/></geometry></visual>
    <collision><origin xyz="0.006953 0.021494 -0.012440" rpy="-2.750413 -1.021842 0.807616"/><geometry><cylinder radius="0.010791" length="0.051579"/></geometry></collision>
    <inertial><origin xyz="0.006953 0.021494 -0.012440"/><mass value="0.01000"/><inertia ixx="1.0642e-05" ixy="0" ixz="0" iyy="1.0642e-05" iyz="0" izz="1.0642e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.005512 -0.003860 0.001401" rpy="1.175817 -1.012609 1.299744"/><geometry><cylinder radius="0.009927" length="0.013748"/></geometry></visual>
    <collision><origin xyz="0.005512 -0.003860 0.001401" rpy="1.175817 -1.012609 1.299744"/><geometry><cylinder radius="0.009927" length="0.013748"/></geometry></collision>
    <inertial><origin xyz="0.005512 -0.003860 0.001401"/><mass value="0.01000"/><inertia ixx="7.5600e-07" ixy="0" ixz="0" iyy="7.5600e-07" iyz="0" izz="7.5600e-07"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="0.001004 0.002787 0.003501" rpy="-0.467949 -0.544445 -1.143409"/><geometry><sphere radius="0.009172"/></geometry></visual>
    <collision><origin xyz="0.001004 0.002787 0.003501" rpy="-0.467949 -0.544445 -1.143409"/><geometry><sphere radius="0.009172"/></geometry></collision>
    <inertial><origin xyz="0.001004 0.002787 0.003501"/><mass value="0.00400"/><inertia ixx="1.3461e-07" ixy="0" ixz="0" iyy="1.3461e-07" iyz="0" izz="1.3461e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.019952" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009810" length="0.039904"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.019952" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009810" length="0.039904"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.019952"/><mass value="0.01000"/><inertia ixx="6.3694e-06" ixy="0" ixz="0" iyy="6.3694e-06" iyz="0" izz="6.3694e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005503 -0.003470 0.011701" rpy="-0.439628 -0.262132 -2.637037"/><geometry><cylinder radius="0.009025" length="0.026776"/></geometry></visual>
    <collision><origin xyz="0.005503 -0.003470 0.011701" rpy="-0.439628 -0.262132 -2.637037"/><geometry><cylinder radius="0.009025" length="0.026776"/></geometry></collision>
    <inertial><origin xyz="0.005503 -0.003470 0.011701"/><mass value="0.01000"/><inertia ixx="2.8679e-06" ixy="0" ixz="0" iyy="2.8679e-06" iyz="0" izz="2.8679e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.006548" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008240" length="0.013096"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006548" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.008240" length="0.013096"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006548"/><mass value="0.01000"/><inertia ixx="6.8604e-07" ixy="0" ixz="0" iyy="6.8604e-07" iyz="0" izz="6.8604e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.024499 -0.010171 -0.007605" rpy="-2.122549 1.017166 -2.446614"/><geometry><box size="0.019620 0.019620 0.055190"/></geometry></visual>
    <collision><origin xyz="0.024499 -0.010171 -0.007605" rpy="-2.122549 1.017166 -2.446614"/><geometry><box size="0.019620 0.019620 0.055190"/></geometry></collision>
    <inertial><origin xyz="0.024499 -0.010171 -0.007605"/><mass value="0.01000"/><inertia ixx="3.0460e-06" ixy="0" ixz="0" iyy="3.0460e-06" iyz="0" izz="3.0460e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.005340 0.005620 -0.006990" rpy="-2.458497 0.528885 -1.314860"/><geometry><cylinder radius="0.009025" length="0.020878"/></geometry></visual>
    <collision><origin xyz="0.005340 0.005620 -0.006990" rpy="-2.458497 0.528885 -1.314860"/><geometry><cylinder radius="0.009025" length="0.020878"/></geometry></collision>
    <inertial><origin xyz="0.005340 0.005620 -0.006990"/><mass value="0.01000"/><inertia ixx="1.7436e-06" ixy="0" ixz="0" iyy="1.7436e-06" iyz="0" izz="1.7436e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.018372" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009810" length="0.036744"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.018372" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009810" length="0.036744"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.018372"/><mass value="0.01000"/><inertia ixx="5.4006e-06" ixy="0" ixz="0" iyy="5.4006e-06" iyz="0" izz="5.4006e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.007410" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018050 0.018050 0.014820"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007410" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018050 0.018050 0.014820"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007410"/><mass value="0.01000"/><inertia ixx="3.2580e-07" ixy="0" ixz="0" iyy="3.2580e-07" iyz="0" izz="3.2580e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.007259" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008240" length="0.014519"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007259" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008240" length="0.014519"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007259"/><mass value="0.01000"/><inertia ixx="8.4315e-07" ixy="0" ixz="0" iyy="8.4315e-07" iyz="0" izz="8.4315e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.004544 -0.002092 0.002260" rpy="-1.026902 0.650833 -1.651128"/><geometry><cylinder radius="0.007455" length="0.010978"/></geometry></visual>
    <collision><origin xyz="0.004544 -0.002092 0.002260" rpy="-1.026902 0.650833 -1.651128"/><geometry><cylinder radius="0.007455" length="0.010978"/></geometry></collision>
    <inertial><origin xyz="0.004544 -0.002092 0.002260"/><mass value="0.01000"/><inertia ixx="4.8204e-07" ixy="0" ixz="0" iyy="4.8204e-07" iyz="0" izz="4.8204e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 0.000000 0.027527" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009810" length="0.055054"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.027527" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009810" length="0.055054"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.027527"/><mass value="0.01000"/><inertia ixx="1.2124e-05" ixy="0" ixz="0" iyy="1.2124e-05" iyz="0" izz="1.2124e-05"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.019796" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018050 0.018050 0.039592"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019796" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018050 0.018050 0.039592"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019796"/><mass value="0.01000"/><inertia ixx="1.5675e-06" ixy="0" ixz="0" iyy="1.5675e-06" iyz="0" izz="1.5675e-06"/></inertial>
  </link>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-3.045858 -0.304659 -0.543735"/>
    <axis xyz="-0.199679 0.339131 0.919303"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist0"/><child link="palm"/>
    <origin xyz="-0.035383 0.032796 -0.019784" rpy="-2.427539 -0.622757 -0.338011"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.044224 -0.029411 -0.056940" rpy="-1.471138 -0.554834 -1.422714"/>
    <axis xyz="-0.360677 -0.377071 -0.853070"/>
    <limit lower="-1.18625" upper="-0.01763" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.013905 0.042988 -0.024881" rpy="1.007363 0.150963 1.827341"/>
    <axis xyz="0.141811 0.510311 0.848217"/>
    <limit lower="-0.16142" upper="1.24873" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="0.011025 -0.007721 0.002802" rpy="-0.846836 -0.910423 -2.085134"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.016952 0.035660 -0.084557" rpy="2.794951 -0.529767 1.909660"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.16388" upper="-0.07256" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 0.000000 0.039904" rpy="-0.288313 -0.423575 2.758328"/>
    <axis xyz="-0.845486 -0.466905 0.259141"/>
    <limit lower="-0.11034" upper="1.19908" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.011006 -0.006941 0.023402" rpy="-0.439628 -0.262132 -2.637037"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.31822" upper="-0.01712" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-0.91728" offset="-0.16833"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.013096" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="0.011853 0.046892 -0.077254" rpy="2.290379 1.035427 0.405931"/>
    <axis xyz="-0.403833 -0.336692 -0.850621"/>
    <limit lower="-0.16106" upper="1.52964" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.048998 -0.020341 -0.015211" rpy="0.538184 -0.045190 -1.387081"/>
    <axis xyz="0.218564 -0.835247 -0.504571"/>
    <limit lower="0.14227" upper="2.10680" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.10281" offset="0.36990"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.010680 0.011241 -0.013981" rpy="-2.750144 -0.586892 1.274367"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.011101 0.058817 -0.068601" rpy="2.793389 -0.537072 1.912732"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16919" upper="0.89974" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.000000 0.000000 0.036744" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.81628" upper="0.03942" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.014820" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.04474" upper="0.64870" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.000000 0.000000 0.014519" rpy="-0.746917 -0.975144 1.684833"/>
    <axis xyz="-0.063841 -0.793014 -0.605849"/>
    <limit lower="-0.14027" upper="1.01535" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.005484 0.069966 -0.061459" rpy="2.785208 -0.572961 1.928255"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07121" upper="1.28453" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.055054" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.08482" upper="1.60410" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.16975" offset="0.05152"/>
  </joint>
</robot>
