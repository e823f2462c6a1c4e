<?xml version="1.0"?>
<robot name="proc_circle_9000339">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.021727" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053930" length="0.043455"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021727" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.053930" length="0.043455"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021727"/><mass value="0.30000"/><inertia ixx="3.4902e-04" ixy="0" ixz="0" iyy="3.4902e-04" iyz="0" izz="3.4902e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.017524" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008506" length="0.035048"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017524" rpy="-0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008506" length="0.035048"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017524"/><mass value="0.01000"/><inertia ixx="4.9134e-06" ixy="0" ixz="0" iyy="4.9134e-06" iyz="0" izz="4.9134e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.005206 0.006975 -0.014118" rpy="-2.596874 0.097167 -0.799965"/><geometry><box size="0.015652 0.015652 0.033170"/></geometry></visual>
    <collision><origin xyz="0.005206 0.006975 -0.014118" rpy="-2.596874 0.097167 -0.799965"/><geometry><box size="0.015652 0.015652 0.033170"/></geometry></collision>
    <inertial><origin xyz="0.005206 0.006975 -0.014118"/><mass value="0.01000"/><inertia ixx="1.1002e-06" ixy="0" ixz="0" iyy="1.1002e-06" iyz="0" izz="1.1002e-06"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="-0.000103 0.002370 0.002728" rpy="-0.395950 0.613207 0.985953"/><geometry><sphere radius="0.007231"/></geometry></visual>
    <collision><origin xyz="-0.000103 0.002370 0.002728" rpy="-0.395950 0.613207 0.985953"/><geometry><sphere radius="0.007231"/></geometry></collision>
    <inertial><origin xyz="-0.000103 0.002370 0.002728"/><mass value="0.00400"/><inertia ixx="8.3648e-08" ixy="0" ixz="0" iyy="8.3648e-08" iyz="0" izz="8.3648e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 -0.000000 0.024512" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017013 0.017013 0.049024"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.024512" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.017013 0.017013 0.049024"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.024512"/><mass value="0.01000"/><inertia ixx="2.4034e-06" ixy="0" ixz="0" iyy="2.4034e-06" iyz="0" izz="2.4034e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.014647 0.006800 0.008165" rpy="0.540011 1.016849 -2.962279"/><geometry><cylinder radius="0.007826" length="0.036191"/></geometry></visual>
    <collision><origin xyz="-0.014647 0.006800 0.008165" rpy="0.540011 1.016849 -2.962279"/><geometry><cylinder radius="0.007826" length="0.036191"/></geometry></collision>
    <inertial><origin xyz="-0.014647 0.006800 0.008165"/><mass value="0.01000"/><inertia ixx="5.2392e-06" ixy="0" ixz="0" iyy="5.2392e-06" iyz="0" izz="5.2392e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000876 0.009198 -0.007482" rpy="-3.079238 0.888529 -1.395582"/><geometry><box size="0.014291 0.014291 0.023778"/></geometry></visual>
    <collision><origin xyz="-0.000876 0.009198 -0.007482" rpy="-3.079238 0.888529 -1.395582"/><geometry><box size="0.014291 0.014291 0.023778"/></geometry></collision>
    <inertial><origin xyz="-0.000876 0.009198 -0.007482"/><mass value="0.01000"/><inertia ixx="5.6539e-07" ixy="0" ixz="0" iyy="5.6539e-07" iyz="0" izz="5.6539e-07"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.019228" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008506" length="0.038457"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.019228" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008506" length="0.038457"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.019228"/><mass value="0.01000"/><inertia ixx="5.9157e-06" ixy="0" ixz="0" iyy="5.9157e-06" iyz="0" izz="5.9157e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000653 0.006626 -0.016901" rpy="2.781577 0.108359 -2.763615"/><geometry><cylinder radius="0.007826" length="0.036330"/></geometry></visual>
    <collision><origin xyz="-0.000653 0.006626 -0.016901" rpy="2.781577 0.108359 -2.763615"/><geometry><cylinder radius="0.007826" length="0.036330"/></geometry></collision>
    <inertial><origin xyz="-0.000653 0.006626 -0.016901"/><mass value="0.01000"/><inertia ixx="5.2796e-06" ixy="0" ixz="0" iyy="5.2796e-06" iyz="0" izz="5.2796e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="0.000000 -0.000000 0.025200" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017013 0.017013 0.050399"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.025200" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.017013 0.017013 0.050399"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.025200"/><mass value="0.01000"/><inertia ixx="2.5401e-06" ixy="0" ixz="0" iyy="2.5401e-06" iyz="0" izz="2.5401e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.024503" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007826" length="0.049006"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.024503" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007826" length="0.049006"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.024503"/><mass value="0.01000"/><inertia ixx="9.6065e-06" ixy="0" ixz="0" iyy="9.6065e-06" iyz="0" izz="9.6065e-06"/></inertial>
  </link>
  <link name="f3_pad">
    <visual><origin xyz="-0.000424 0.001639 0.003194" rpy="0.436711 -0.223728 -2.445018"/><geometry><sphere radius="0.007231"/></geometry></visual>
    <collision><origin xyz="-0.000424 0.001639 0.003194" rpy="0.436711 -0.223728 -2.445018"/><geometry><sphere radius="0.007231"/></geometry></collision>
    <inertial><origin xyz="-0.000424 0.001639 0.003194"/><mass value="0.00400"/><inertia ixx="8.3648e-08" ixy="0" ixz="0" iyy="8.3648e-08" iyz="0" izz="8.3648e-08"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 -0.000000 0.022722" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008506" length="0.045445"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.022722" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008506" length="0.045445"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.022722"/><mass value="0.01000"/><inertia ixx="8.2609e-06" ixy="0" ixz="0" iyy="8.2609e-06" iyz="0" izz="8.2609e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="0.000000 0.000000 0.015802" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015652 0.015652 0.031604"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015802" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.015652 0.015652 0.031604"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015802"/><mass value="0.01000"/><inertia ixx="9.9878e-07" ixy="0" ixz="0" iyy="9.9878e-07" iyz="0" izz="9.9878e-07"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.028758 -0.026967 -0.053961" rpy="3.066674 -0.000000 0.817540"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23355" upper="0.49365" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.000000 -0.000000 0.035048" rpy="2.682720 -0.319292 -0.751948"/>
    <axis xyz="0.693445 -0.713948 -0.097015"/>
    <limit lower="-0.68986" upper="1.56123" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.24542" offset="-0.02506"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_pad"/>
    <origin xyz="0.010412 0.013949 -0.028235" rpy="-2.062374 -0.456003 0.184797"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.009200 -0.038335 -0.053961" rpy="2.859423 -0.000000 -0.235542"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.05860" upper="0.49719" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 -0.000000 0.049024" rpy="0.694488 0.943201 -2.649817"/>
    <axis xyz="-0.517614 -0.093823 -0.850454"/>
    <limit lower="0.04257" upper="0.90997" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.029295 0.013601 0.016329" rpy="1.161660 0.405860 1.263885"/>
    <axis xyz="0.109918 -0.620900 -0.776145"/>
    <limit lower="-0.19730" upper="0.92386" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l3"/><child link="f1_tip"/>
    <origin xyz="-0.001752 0.018396 -0.014964" rpy="-3.079238 0.888529 -1.395582"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="-0.038990 -0.005834 -0.053961" rpy="3.049028 -0.000000 -1.422263"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.24453" upper="1.58638" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 -0.000000 0.038457" rpy="2.767949 0.035947 -2.750673"/>
    <axis xyz="-0.923962 -0.366877 -0.108147"/>
    <limit lower="-0.30184" upper="2.10196" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.25828" offset="0.05585"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="-0.001306 0.013252 -0.033802" rpy="2.781577 0.108359 -2.763615"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="-0.014725 0.036570 -0.053961" rpy="3.073992 -0.000000 -2.758803"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.000000 0.000000 0.050399" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f3_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f3_pad_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_pad"/>
    <origin xyz="0.000000 0.000000 0.049006" rpy="0.474128 0.117430 2.423579"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="finger_mount"/><child link="f4_l1"/>
    <origin xyz="0.033175 0.021299 -0.053961" rpy="3.129920 0.000000 2.141549"/>
    <axis xyz="1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.36228" upper="1.19702" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="0.000000 0.000000 0.045445" rpy="-0.000000 0.000000 -0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.51467" upper="0.04532" effort="2" velocity="4"/>
  </joint>
</robot>
