<?xml version="1.0"?>
<robot name="proc_opposed_9000464">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.017473" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.051311 0.095831 0.034946"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.017473" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.051311 0.095831 0.034946"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.017473"/><mass value="0.30000"/><inertia ixx="2.7551e-04" ixy="0" ixz="0" iyy="2.7551e-04" iyz="0" izz="2.7551e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010851"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010851"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.3548e-07" ixy="0" ixz="0" iyy="2.3548e-07" iyz="0" izz="2.3548e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.028731" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021702 0.021702 0.057461"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.028731" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.021702 0.021702 0.057461"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.028731"/><mass value="0.01000"/><inertia ixx="3.3018e-06" ixy="0" ixz="0" iyy="3.3018e-06" iyz="0" izz="3.3018e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 -0.000000 0.021065" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019965 0.019965 0.042129"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.021065" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.019965 0.019965 0.042129"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.021065"/><mass value="0.01000"/><inertia ixx="1.7749e-06" ixy="0" ixz="0" iyy="1.7749e-06" iyz="0" izz="1.7749e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.748261 0.392812 -2.657097"/><geometry><sphere radius="0.010851"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.748261 0.392812 -2.657097"/><geometry><sphere radius="0.010851"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3548e-07" ixy="0" ixz="0" iyy="2.3548e-07" iyz="0" izz="2.3548e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.001230 0.030738 0.003286" rpy="-1.090977 1.338639 0.508756"/><geometry><cylinder radius="0.010851" length="0.061876"/></geometry></visual>
    <collision><origin xyz="-0.001230 0.030738 0.003286" rpy="-1.090977 1.338639 0.508756"/><geometry><cylinder radius="0.010851" length="0.061876"/></geometry></collision>
    <inertial><origin xyz="-0.001230 0.030738 0.003286"/><mass value="0.01000"/><inertia ixx="1.5315e-05" ixy="0" ixz="0" iyy="1.5315e-05" iyz="0" izz="1.5315e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.020146" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009983" length="0.040293"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020146" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009983" length="0.040293"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020146"/><mass value="0.01000"/><inertia ixx="6.4940e-06" ixy="0" ixz="0" iyy="6.4940e-06" iyz="0" izz="6.4940e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.003770 0.001434 0.002236" rpy="0.537548 -0.971122 -0.989009"/><geometry><sphere radius="0.009223"/></geometry></visual>
    <collision><origin xyz="-0.003770 0.001434 0.002236" rpy="0.537548 -0.971122 -0.989009"/><geometry><sphere radius="0.009223"/></geometry></collision>
    <inertial><origin xyz="-0.003770 0.001434 0.002236"/><mass value="0.00400"/><inertia ixx="1.3611e-07" ixy="0" ixz="0" iyy="1.3611e-07" iyz="0" izz="1.3611e-07"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010851"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010851"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3548e-07" ixy="0" ixz="0" iyy="2.3548e-07" iyz="0" izz="2.3548e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="-0.001812 0.015161 0.018541" rpy="-0.384449 0.586789 1.058692"/><geometry><box size="0.021702 0.021702 0.048038"/></geometry></visual>
    <collision><origin xyz="-0.001812 0.015161 0.018541" rpy="-0.384449 0.586789 1.058692"/><geometry><box size="0.021702 0.021702 0.048038"/></geometry></collision>
    <inertial><origin xyz="-0.001812 0.015161 0.018541"/><mass value="0.01000"/><inertia ixx="2.3077e-06" ixy="0" ixz="0" iyy="2.3077e-06" iyz="0" izz="2.3077e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.013868" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013868"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.013868" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.013868"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.013868"/><mass value="0.01000"/><inertia ixx="7.6924e-07" ixy="0" ixz="0" iyy="7.6924e-07" iyz="0" izz="7.6924e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010851"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010851"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3548e-07" ixy="0" ixz="0" iyy="2.3548e-07" iyz="0" izz="2.3548e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.005625 0.014794 -0.017211" rpy="-2.438555 0.265847 -0.663937"/><geometry><box size="0.021702 0.021702 0.046763"/></geometry></visual>
    <collision><origin xyz="0.005625 0.014794 -0.017211" rpy="-2.438555 0.265847 -0.663937"/><geometry><box size="0.021702 0.021702 0.046763"/></geometry></collision>
    <inertial><origin xyz="0.005625 0.014794 -0.017211"/><mass value="0.01000"/><inertia ixx="2.1868e-06" ixy="0" ixz="0" iyy="2.1868e-06" iyz="0" izz="2.1868e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.001394 0.002227 0.015709" rpy="0.129143 -0.104122 -1.907122"/><geometry><cylinder radius="0.009983" length="0.031854"/></geometry></visual>
    <collision><origin xyz="-0.001394 0.002227 0.015709" rpy="0.129143 -0.104122 -1.907122"/><geometry><cylinder radius="0.009983" length="0.031854"/></geometry></collision>
    <inertial><origin xyz="-0.001394 0.002227 0.015709"/><mass value="0.01000"/><inertia ixx="4.0587e-06" ixy="0" ixz="0" iyy="4.0587e-06" iyz="0" izz="4.0587e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.012830" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018229 0.018229 0.025660"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.012830" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018229 0.018229 0.025660"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.012830"/><mass value="0.01000"/><inertia ixx="6.5844e-07" ixy="0" ixz="0" iyy="6.5844e-07" iyz="0" izz="6.5844e-07"/></inertial>
  </link>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.010805 0.033065 0.047797" rpy="-0.182596 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.22366" upper="0.22366" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 -0.000000" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.42396" upper="1.22507" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.057461" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.27248" upper="1.49438" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="1.01081" offset="0.20607"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 -0.000000 0.042129" rpy="1.242258 -0.336575 -1.984971"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.010805 0.033065 0.047797" rpy="-2.689015 -0.577256 -2.920208"/>
    <axis xyz="-0.491378 0.174484 0.853290"/>
    <limit lower="0.00000" upper="0.37455" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-1.189958 -0.308437 -1.454878"/>
    <axis xyz="-0.200938 -0.112069 0.973172"/>
    <limit lower="-1.18804" upper="0.49653" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.002459 0.061477 0.006572" rpy="-1.090977 1.338639 0.508756"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.44476" upper="1.42033" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="-1.04780" offset="0.12550"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.040293" rpy="0.570491 0.956975 1.002222"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="-0.010805 -0.033065 0.047797" rpy="-0.024048 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.26182" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.685436 0.075497 -1.149208"/>
    <axis xyz="0.408045 0.725897 -0.553690"/>
    <limit lower="-0.29263" upper="1.52929" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.003623 0.030322 0.037083" rpy="-0.384449 0.586789 1.058692"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.09992" upper="1.40612" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.77173" offset="0.17592"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.027735" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="0.010805 -0.033065 0.047797" rpy="-0.228340 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="0.00000" upper="0.24787" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.431576 -0.242941 -0.671491"/>
    <axis xyz="-0.759905 0.594575 0.262727"/>
    <limit lower="-0.71386" upper="0.16704" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.011249 0.029587 -0.034421" rpy="2.754113 0.451199 -2.769858"/>
    <axis xyz="0.328233 0.938861 -0.103934"/>
    <limit lower="-0.98516" upper="0.00766" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="-0.002789 0.004453 0.031417" rpy="0.129143 -0.104122 -1.907122"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.11542" upper="1.27465" effort="2" velocity="4"/>
    <mimic joint="f3_j2" multiplier="-1.06689" offset="0.17359"/>
  </joint>
</robot>
