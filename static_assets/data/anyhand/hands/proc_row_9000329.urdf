<?xml version="1.0"?>
<robot name="proc_row_9000329">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.034379" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014741" length="0.068758"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.034379" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.014741" length="0.068758"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.034379"/><mass value="0.50000"/><inertia ixx="9.4552e-04" ixy="0" ixz="0" iyy="9.4552e-04" iyz="0" izz="9.4552e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.000292 -0.001121 0.033606" rpy="0.004640 0.034143 -1.690731"/><geometry><box size="0.063250 0.032811 0.067252"/></geometry></visual>
    <collision><origin xyz="-0.000292 -0.001121 0.033606" rpy="0.004640 0.034143 -1.690731"/><geometry><box size="0.063250 0.032811 0.067252"/></geometry></collision>
    <inertial><origin xyz="-0.000292 -0.001121 0.033606"/><mass value="0.30000"/><inertia ixx="1.3568e-04" ixy="0" ixz="0" iyy="1.3568e-04" iyz="0" izz="1.3568e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_opp">
    <visual><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.875381 -0.085843 2.256649"/><geometry><sphere radius="0.010766"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.000000" rpy="0.875381 -0.085843 2.256649"/><geometry><sphere radius="0.010766"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.3181e-07" ixy="0" ixz="0" iyy="2.3181e-07" iyz="0" izz="2.3181e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.000000 0.000000 0.021431" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010766" length="0.042862"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.021431" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.010766" length="0.042862"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.021431"/><mass value="0.01000"/><inertia ixx="7.3485e-06" ixy="0" ixz="0" iyy="7.3485e-06" iyz="0" izz="7.3485e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.001209 0.020311 -0.000898" rpy="-1.674231 1.129497 -0.034138"/><geometry><box size="0.019809 0.019809 0.040734"/></geometry></visual>
    <collision><origin xyz="-0.001209 0.020311 -0.000898" rpy="-1.674231 1.129497 -0.034138"/><geometry><box size="0.019809 0.019809 0.040734"/></geometry></collision>
    <inertial><origin xyz="-0.001209 0.020311 -0.000898"/><mass value="0.01000"/><inertia ixx="1.6593e-06" ixy="0" ixz="0" iyy="1.6593e-06" iyz="0" izz="1.6593e-06"/></inertial>
  </link>
  <link name="th_pad">
    <visual><origin xyz="-0.001830 0.002682 0.003224" rpy="0.503459 0.636126 2.917099"/><geometry><sphere radius="0.009151"/></geometry></visual>
    <collision><origin xyz="-0.001830 0.002682 0.003224" rpy="0.503459 0.636126 2.917099"/><geometry><sphere radius="0.009151"/></geometry></collision>
    <inertial><origin xyz="-0.001830 0.002682 0.003224"/><mass value="0.00400"/><inertia ixx="1.3399e-07" ixy="0" ixz="0" iyy="1.3399e-07" iyz="0" izz="1.3399e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.343175 1.255666 2.033540"/><geometry><sphere radius="0.009787"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="-1.343175 1.255666 2.033540"/><geometry><sphere radius="0.009787"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9158e-07" ixy="0" ixz="0" iyy="1.9158e-07" iyz="0" izz="1.9158e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.004646 0.016147 0.008393" rpy="-0.928056 -0.729496 -0.182726"/><geometry><box size="0.019575 0.019575 0.037564"/></geometry></visual>
    <collision><origin xyz="-0.004646 0.016147 0.008393" rpy="-0.928056 -0.729496 -0.182726"/><geometry><box size="0.019575 0.019575 0.037564"/></geometry></collision>
    <inertial><origin xyz="-0.004646 0.016147 0.008393"/><mass value="0.01000"/><inertia ixx="1.4110e-06" ixy="0" ixz="0" iyy="1.4110e-06" iyz="0" izz="1.4110e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.009522" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018009 0.018009 0.019044"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.009522" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018009 0.018009 0.019044"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.009522"/><mass value="0.01000"/><inertia ixx="3.6266e-07" ixy="0" ixz="0" iyy="3.6266e-07" iyz="0" izz="3.6266e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.005067 0.000968 -0.006797" rpy="2.498049 -0.092655 -1.882272"/><geometry><box size="0.016443 0.016443 0.017067"/></geometry></visual>
    <collision><origin xyz="-0.005067 0.000968 -0.006797" rpy="2.498049 -0.092655 -1.882272"/><geometry><box size="0.016443 0.016443 0.017067"/></geometry></collision>
    <inertial><origin xyz="-0.005067 0.000968 -0.006797"/><mass value="0.01000"/><inertia ixx="2.9127e-07" ixy="0" ixz="0" iyy="2.9127e-07" iyz="0" izz="2.9127e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009787"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009787"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9158e-07" ixy="0" ixz="0" iyy="1.9158e-07" iyz="0" izz="1.9158e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="-0.030933 0.002356 -0.012032" rpy="-2.531502 1.113881 0.585759"/><geometry><box size="0.019575 0.019575 0.066549"/></geometry></visual>
    <collision><origin xyz="-0.030933 0.002356 -0.012032" rpy="-2.531502 1.113881 0.585759"/><geometry><box size="0.019575 0.019575 0.066549"/></geometry></collision>
    <inertial><origin xyz="-0.030933 0.002356 -0.012032"/><mass value="0.01000"/><inertia ixx="4.4288e-06" ixy="0" ixz="0" iyy="4.4288e-06" iyz="0" izz="4.4288e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.017405" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018009 0.018009 0.034809"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.017405" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018009 0.018009 0.034809"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.017405"/><mass value="0.01000"/><inertia ixx="1.2117e-06" ixy="0" ixz="0" iyy="1.2117e-06" iyz="0" izz="1.2117e-06"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="1.513579 -0.393278 -1.508681"/><geometry><sphere radius="0.009787"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="1.513579 -0.393278 -1.508681"/><geometry><sphere radius="0.009787"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="1.9158e-07" ixy="0" ixz="0" iyy="1.9158e-07" iyz="0" izz="1.9158e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.020467" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009787" length="0.040934"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.020467" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009787" length="0.040934"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.020467"/><mass value="0.01000"/><inertia ixx="6.7025e-06" ixy="0" ixz="0" iyy="6.7025e-06" iyz="0" izz="6.7025e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 0.000000 0.018823" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018009 0.018009 0.037646"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018823" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018009 0.018009 0.037646"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018823"/><mass value="0.01000"/><inertia ixx="1.4172e-06" ixy="0" ixz="0" iyy="1.4172e-06" iyz="0" izz="1.4172e-06"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 0.000000 0.006963" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016443 0.016443 0.013926"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006963" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016443 0.016443 0.013926"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006963"/><mass value="0.01000"/><inertia ixx="2.7036e-07" ixy="0" ixz="0" iyy="2.7036e-07" iyz="0" izz="2.7036e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009787"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.009787"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="1.9158e-07" ixy="0" ixz="0" iyy="1.9158e-07" iyz="0" izz="1.9158e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.007613 0.002104 0.029953" rpy="0.253782 0.046033 1.664892"/><geometry><cylinder radius="0.009787" length="0.061953"/></geometry></visual>
    <collision><origin xyz="0.007613 0.002104 0.029953" rpy="0.253782 0.046033 1.664892"/><geometry><cylinder radius="0.009787" length="0.061953"/></geometry></collision>
    <inertial><origin xyz="0.007613 0.002104 0.029953"/><mass value="0.01000"/><inertia ixx="1.5353e-05" ixy="0" ixz="0" iyy="1.5353e-05" iyz="0" izz="1.5353e-05"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.020176 -0.018405" rpy="-1.532112 -1.450614 3.069043"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.016112 -0.002638 0.020240" rpy="-1.566157 0.034143 -1.690731"/>
  </joint>
  <joint name="th_opp_joint" type="revolute">
    <parent link="finger_mount"/><child link="th_opp"/>
    <origin xyz="-0.026599 0.008594 -0.052743" rpy="2.636823 1.099167 -1.540969"/>
    <axis xyz="-0.454136 -0.456722 0.764961"/>
    <limit lower="-0.74501" upper="0.74501" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="th_opp"/><child link="th_l1"/>
    <origin xyz="-0.000000 -0.000000 0.000000" rpy="0.875381 -0.085843 2.256649"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.35047" upper="0.02942" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.042862" rpy="1.614988 0.059391 -1.128938"/>
    <axis xyz="0.426866 -0.014578 -0.904198"/>
    <limit lower="-0.18155" upper="1.32358" effort="2" velocity="4"/>
  </joint>
  <joint name="th_pad_joint" type="fixed">
    <parent link="th_l2"/><child link="th_pad"/>
    <origin xyz="-0.002418 0.040623 -0.001796" rpy="0.409017 -1.189740 -1.250532"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f0_spread"/>
    <origin xyz="-0.016054 -0.058864 -0.013207" rpy="-1.884872 -0.213156 1.766637"/>
    <axis xyz="0.211545 -0.929558 -0.301946"/>
    <limit lower="0.00000" upper="0.42511" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="3.046605 1.132777 -0.874791"/>
    <axis xyz="-0.733099 0.135468 -0.666494"/>
    <limit lower="-0.73552" upper="0.00200" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.009293 0.032294 0.016785" rpy="-0.928056 -0.729496 -0.182726"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.02086" upper="0.89636" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.019044" rpy="3.000135 0.635829 -1.959798"/>
    <axis xyz="-0.305149 -0.947800 0.092522"/>
    <limit lower="-0.17377" upper="0.66899" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f1_spread"/>
    <origin xyz="-0.005351 -0.058864 -0.017957" rpy="1.570796 -0.000000 0.103400"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.26040" upper="0.26040" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="2.948214 1.193445 0.066942"/>
    <axis xyz="0.367634 0.243900 -0.897418"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.061867 0.004712 -0.024063" rpy="-2.531502 1.113881 0.585759"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.67350" upper="2.99042" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="0.72350"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f2_spread"/>
    <origin xyz="0.005351 -0.058864 -0.013545" rpy="0.395876 -0.033332 1.631520"/>
    <axis xyz="0.033326 0.385403 0.922146"/>
    <limit lower="-0.49766" upper="0.49766" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="1.513579 -0.393278 -1.508681"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.00940" upper="0.87664" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.040934" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.07279" upper="0.77528" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 0.000000 0.037646" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.67902" upper="0.05265" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="-0.000000 0.000000 0.013926" rpy="0.000000 0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="finger_mount"/><child link="f3_spread"/>
    <origin xyz="0.016054 -0.058864 -0.015752" rpy="1.570796 -0.000000 0.061744"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.24814" upper="0.24814" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.070142 -0.248315 -1.667776"/>
    <axis xyz="-0.093858 0.994522 -0.046017"/>
    <limit lower="-0.17493" upper="1.48018" effort="2" velocity="4"/>
  </joint>
</robot>
