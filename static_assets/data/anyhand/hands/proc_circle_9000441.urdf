<?xml version="1.0"?>
<robot name="proc_circle_9000441">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.070484" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019758" length="0.140968"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.070484" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.019758" length="0.140968"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.070484"/><mass value="0.50000"/><inertia ixx="3.9744e-03" ixy="0" ixz="0" iyy="3.9744e-03" iyz="0" izz="3.9744e-03"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.009933 0.001266 -0.024767" rpy="-3.056928 -0.375212 -0.100843"/><geometry><cylinder radius="0.053962" length="0.053430"/></geometry></visual>
    <collision><origin xyz="0.009933 0.001266 -0.024767" rpy="-3.056928 -0.375212 -0.100843"/><geometry><cylinder radius="0.053962" length="0.053430"/></geometry></collision>
    <inertial><origin xyz="0.009933 0.001266 -0.024767"/><mass value="0.30000"/><inertia ixx="3.4942e-04" ixy="0" ixz="0" iyy="3.4942e-04" iyz="0" izz="3.4942e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007473"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 -0.000000"/><geometry><sphere radius="0.007473"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1169e-07" ixy="0" ixz="0" iyy="1.1169e-07" iyz="0" izz="1.1169e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.014873 0.004867 -0.016409" rpy="-2.510106 -0.458835 -0.710051"/><geometry><box size="0.014946 0.014946 0.045348"/></geometry></visual>
    <collision><origin xyz="0.014873 0.004867 -0.016409" rpy="-2.510106 -0.458835 -0.710051"/><geometry><box size="0.014946 0.014946 0.045348"/></geometry></collision>
    <inertial><origin xyz="0.014873 0.004867 -0.016409"/><mass value="0.01000"/><inertia ixx="2.0565e-06" ixy="0" ixz="0" iyy="2.0565e-06" iyz="0" izz="2.0565e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.003144 0.005829 -0.006561" rpy="-2.447468 0.413714 -0.944634"/><geometry><cylinder radius="0.006875" length="0.018644"/></geometry></visual>
    <collision><origin xyz="0.003144 0.005829 -0.006561" rpy="-2.447468 0.413714 -0.944634"/><geometry><cylinder radius="0.006875" length="0.018644"/></geometry></collision>
    <inertial><origin xyz="0.003144 0.005829 -0.006561"/><mass value="0.01000"/><inertia ixx="1.3904e-06" ixy="0" ixz="0" iyy="1.3904e-06" iyz="0" izz="1.3904e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007473"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007473"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1169e-07" ixy="0" ixz="0" iyy="1.1169e-07" iyz="0" izz="1.1169e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.031012" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014946 0.014946 0.062024"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.031012" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.014946 0.014946 0.062024"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.031012"/><mass value="0.01000"/><inertia ixx="3.8469e-06" ixy="0" ixz="0" iyy="3.8469e-06" iyz="0" izz="3.8469e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 -0.000000 0.009918" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013750 0.013750 0.019836"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.009918" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.013750 0.013750 0.019836"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.009918"/><mass value="0.01000"/><inertia ixx="3.9347e-07" ixy="0" ixz="0" iyy="3.9347e-07" iyz="0" izz="3.9347e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.005277" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006277" length="0.010554"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005277" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006277" length="0.010554"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005277"/><mass value="0.01000"/><inertia ixx="4.4552e-07" ixy="0" ixz="0" iyy="4.4552e-07" iyz="0" izz="4.4552e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-2.100013 0.202625 -1.675613"/><geometry><sphere radius="0.007473"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-2.100013 0.202625 -1.675613"/><geometry><sphere radius="0.007473"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.1169e-07" ixy="0" ixz="0" iyy="1.1169e-07" iyz="0" izz="1.1169e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.000000 0.000000 0.054544" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007473" length="0.109088"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.054544" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007473" length="0.109088"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.054544"/><mass value="0.01000"/><inertia ixx="4.7601e-05" ixy="0" ixz="0" iyy="4.7601e-05" iyz="0" izz="4.7601e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.051054 0.380964 -1.495882"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.000920 -0.028976 -0.068961" rpy="-2.998955 -0.270457 -0.688421"/>
    <axis xyz="-0.000000 0.000000 -1.000000"/>
    <limit lower="-0.27996" upper="0.27996" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.853260 -0.715407 -0.449350"/>
    <axis xyz="0.679894 -0.584448 0.442904"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.029745 0.009733 -0.032817" rpy="-0.794441 -0.414791 0.409120"/>
    <axis xyz="0.536597 -0.741923 -0.402013"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.006288 0.011658 -0.013121" rpy="-2.447468 0.413714 -0.944634"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.005719 0.039031 -0.063561" rpy="3.080466 0.359421 -2.636787"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.22942" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01714" upper="0.47514" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.062024" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65799" upper="0.11651" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.019836" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02971" upper="1.07818" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="0.000000 -0.000000 0.010554" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.060512 -0.004104 -0.043791" rpy="3.100963 1.533189 0.012559"/>
    <axis xyz="-0.869095 -0.010728 0.494529"/>
    <limit lower="-0.42813" upper="0.42813" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.100013 0.202625 -1.675613"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.38630" upper="1.26103" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="-0.000000 -0.000000 0.109088" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
