<?xml version="1.0"?>
<robot name="proc_row_9000474">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.035341" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012172" length="0.070682"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.035341" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012172" length="0.070682"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.035341"/><mass value="0.50000"/><inertia ixx="9.9920e-04" ixy="0" ixz="0" iyy="9.9920e-04" iyz="0" izz="9.9920e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.004790 -0.023269 -0.024920" rpy="2.381958 0.060001 -0.139966"/><geometry><box size="0.090897 0.015672 0.068859"/></geometry></visual>
    <collision><origin xyz="-0.004790 -0.023269 -0.024920" rpy="2.381958 0.060001 -0.139966"/><geometry><box size="0.090897 0.015672 0.068859"/></geometry></collision>
    <inertial><origin xyz="-0.004790 -0.023269 -0.024920"/><mass value="0.30000"/><inertia ixx="2.4787e-04" ixy="0" ixz="0" iyy="2.4787e-04" iyz="0" izz="2.4787e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.001769 0.017770 0.021529" rpy="0.677144 0.157831 3.047765"/><geometry><cylinder radius="0.007342" length="0.055943"/></geometry></visual>
    <collision><origin xyz="-0.001769 0.017770 0.021529" rpy="0.677144 0.157831 3.047765"/><geometry><cylinder radius="0.007342" length="0.055943"/></geometry></collision>
    <inertial><origin xyz="-0.001769 0.017770 0.021529"/><mass value="0.01000"/><inertia ixx="1.2518e-05" ixy="0" ixz="0" iyy="1.2518e-05" iyz="0" izz="1.2518e-05"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="0.000000 0.000000 0.013624" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006754" length="0.027248"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.013624" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006754" length="0.027248"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.013624"/><mass value="0.01000"/><inertia ixx="2.9699e-06" ixy="0" ixz="0" iyy="2.9699e-06" iyz="0" izz="2.9699e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006674"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006674"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.9087e-08" ixy="0" ixz="0" iyy="8.9087e-08" iyz="0" izz="8.9087e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.015594 0.039127 0.030847" rpy="-0.795622 -0.565612 -0.104266"/><geometry><cylinder radius="0.006674" length="0.104415"/></geometry></visual>
    <collision><origin xyz="-0.015594 0.039127 0.030847" rpy="-0.795622 -0.565612 -0.104266"/><geometry><cylinder radius="0.006674" length="0.104415"/></geometry></collision>
    <inertial><origin xyz="-0.015594 0.039127 0.030847"/><mass value="0.01000"/><inertia ixx="4.3610e-05" ixy="0" ixz="0" iyy="4.3610e-05" iyz="0" izz="4.3610e-05"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 0.000000 0.002836" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005673"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.002836" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.005673"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.002836"/><mass value="0.00400"/><inertia ixx="5.1493e-08" ixy="0" ixz="0" iyy="5.1493e-08" iyz="0" izz="5.1493e-08"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.447233 0.285815 -2.127893"/><geometry><sphere radius="0.006674"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.447233 0.285815 -2.127893"/><geometry><sphere radius="0.006674"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="8.9087e-08" ixy="0" ixz="0" iyy="8.9087e-08" iyz="0" izz="8.9087e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.011573" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006674" length="0.023146"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011573" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.006674" length="0.023146"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011573"/><mass value="0.01000"/><inertia ixx="2.1430e-06" ixy="0" ixz="0" iyy="2.1430e-06" iyz="0" izz="2.1430e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.011082" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012280 0.012280 0.022164"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.011082" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.012280 0.012280 0.022164"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.011082"/><mass value="0.01000"/><inertia ixx="4.9125e-07" ixy="0" ixz="0" iyy="4.9125e-07" iyz="0" izz="4.9125e-07"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.010541" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005606" length="0.021082"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.010541" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.005606" length="0.021082"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.010541"/><mass value="0.01000"/><inertia ixx="1.7778e-06" ixy="0" ixz="0" iyy="1.7778e-06" iyz="0" izz="1.7778e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.002407 -0.000890 0.004492" rpy="0.380333 -0.362249 1.941855"/><geometry><sphere radius="0.005173"/></geometry></visual>
    <collision><origin xyz="0.002407 -0.000890 0.004492" rpy="0.380333 -0.362249 1.941855"/><geometry><sphere radius="0.005173"/></geometry></collision>
    <inertial><origin xyz="0.002407 -0.000890 0.004492"/><mass value="0.01000"/><inertia ixx="1.0706e-07" ixy="0" ixz="0" iyy="1.0706e-07" iyz="0" izz="1.0706e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="2.100739 -0.422392 -0.011311"/><geometry><sphere radius="0.006674"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="2.100739 -0.422392 -0.011311"/><geometry><sphere radius="0.006674"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.9087e-08" ixy="0" ixz="0" iyy="8.9087e-08" iyz="0" izz="8.9087e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.015555 0.026871 -0.038863" rpy="2.601074 -0.424657 2.015228"/><geometry><cylinder radius="0.006674" length="0.099485"/></geometry></visual>
    <collision><origin xyz="0.015555 0.026871 -0.038863" rpy="2.601074 -0.424657 2.015228"/><geometry><cylinder radius="0.006674" length="0.099485"/></geometry></collision>
    <inertial><origin xyz="0.015555 0.026871 -0.038863"/><mass value="0.01000"/><inertia ixx="3.9589e-05" ixy="0" ixz="0" iyy="3.9589e-05" iyz="0" izz="3.9589e-05"/></inertial>
  </link>
  <link name="f2_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.020658 -0.009836" rpy="-0.811144 0.060301 0.139838"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.043947 0.003997 -0.031983" rpy="-1.394062 0.801161 0.609838"/>
    <axis xyz="-0.983227 0.092526 -0.157177"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.003539 0.035540 0.043058" rpy="0.677144 0.157831 3.047765"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l2"/><child link="th_tip"/>
    <origin xyz="0.000000 0.000000 0.027248" rpy="-0.601335 -0.385462 1.432225"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.041470 -0.045013 -0.057119" rpy="2.375765 0.128517 -0.205699"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.24446" upper="0.24446" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.903188 0.303318 0.495271"/>
    <axis xyz="-0.839676 0.087868 -0.535933"/>
    <limit lower="-1.67567" upper="0.08193" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_pad"/>
    <origin xyz="-0.031188 0.078254 0.061693" rpy="-0.795622 -0.565612 -0.104266"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="-0.010808 -0.052654 -0.055877" rpy="-0.730685 -0.669625 2.087652"/>
    <axis xyz="-0.043318 -0.302648 0.952117"/>
    <limit lower="-0.45843" upper="0.45843" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.447233 0.285815 -2.127893"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.05653" upper="0.81135" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.023146" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05298" upper="0.76724" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.000000 0.000000 0.022164" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.90552" upper="0.14512" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.021082" rpy="-0.195618 -0.483952 -1.963902"/>
    <axis xyz="0.339070 -0.871463 -0.354378"/>
    <limit lower="-0.83025" upper="0.23285" effort="2" velocity="4"/>
    <mimic joint="f1_j3" multiplier="0.91667" offset="0.04982"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.020182 -0.056355 -0.058378" rpy="0.316306 0.423920 0.032974"/>
    <axis xyz="0.359409 0.501451 -0.787002"/>
    <limit lower="-0.47021" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="0.248266 -0.385712 -2.284520"/>
    <axis xyz="-0.391757 0.822664 0.412008"/>
    <limit lower="-0.18233" upper="1.63303" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l1"/><child link="f2_tip"/>
    <origin xyz="0.031109 0.053741 -0.077726" rpy="2.601074 -0.424657 2.015228"/>
  </joint>
</robot>
