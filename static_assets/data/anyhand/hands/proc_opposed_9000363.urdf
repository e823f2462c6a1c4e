<?xml version="1.0"?>
<robot name="proc_opposed_9000363">
  <link name="palm">
    <visual><origin xyz="-0.003802 0.013096 -0.014250" rpy="2.428143 -0.299402 3.095731"/><geometry><box size="0.075069 0.092209 0.039447"/></geometry></visual>
    <collision><origin xyz="-0.003802 0.013096 -0.014250" rpy="2.428143 -0.299402 3.095731"/><geometry><box size="0.075069 0.092209 0.039447"/></geometry></collision>
    <inertial><origin xyz="-0.003802 0.013096 -0.014250"/><mass value="0.30000"/><inertia ixx="2.5508e-04" ixy="0" ixz="0" iyy="2.5508e-04" iyz="0" izz="2.5508e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.020048 0.005679 -0.013162" rpy="2.620264 -0.907325 -2.787702"/><geometry><cylinder radius="0.008132" length="0.049291"/></geometry></visual>
    <collision><origin xyz="-0.020048 0.005679 -0.013162" rpy="2.620264 -0.907325 -2.787702"/><geometry><cylinder radius="0.008132" length="0.049291"/></geometry></collision>
    <inertial><origin xyz="-0.020048 0.005679 -0.013162"/><mass value="0.01000"/><inertia ixx="9.7184e-06" ixy="0" ixz="0" iyy="9.7184e-06" iyz="0" izz="9.7184e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.014927" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007481" length="0.029854"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.014927" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007481" length="0.029854"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.014927"/><mass value="0.01000"/><inertia ixx="3.5651e-06" ixy="0" ixz="0" iyy="3.5651e-06" iyz="0" izz="3.5651e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.006602 0.001986 0.002093" rpy="1.110853 0.857311 -2.221361"/><geometry><sphere radius="0.007205"/></geometry></visual>
    <collision><origin xyz="-0.006602 0.001986 0.002093" rpy="1.110853 0.857311 -2.221361"/><geometry><sphere radius="0.007205"/></geometry></collision>
    <inertial><origin xyz="-0.006602 0.001986 0.002093"/><mass value="0.01000"/><inertia ixx="2.0762e-07" ixy="0" ixz="0" iyy="2.0762e-07" iyz="0" izz="2.0762e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.019922" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016263 0.016263 0.039843"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.019922" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016263 0.016263 0.039843"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.019922"/><mass value="0.01000"/><inertia ixx="1.5875e-06" ixy="0" ixz="0" iyy="1.5875e-06" iyz="0" izz="1.5875e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.010527 -0.013852 0.002972" rpy="1.167540 -1.127358 1.017664"/><geometry><box size="0.014962 0.014962 0.035300"/></geometry></visual>
    <collision><origin xyz="0.010527 -0.013852 0.002972" rpy="1.167540 -1.127358 1.017664"/><geometry><box size="0.014962 0.014962 0.035300"/></geometry></collision>
    <inertial><origin xyz="0.010527 -0.013852 0.002972"/><mass value="0.01000"/><inertia ixx="1.2461e-06" ixy="0" ixz="0" iyy="1.2461e-06" iyz="0" izz="1.2461e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008182" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006831" length="0.016364"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008182" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006831" length="0.016364"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008182"/><mass value="0.01000"/><inertia ixx="1.0712e-06" ixy="0" ixz="0" iyy="1.0712e-06" iyz="0" izz="1.0712e-06"/></inertial>
  </link>
  <link name="f1_l4">
    <visual><origin xyz="0.000000 -0.000000 0.004727" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006180" length="0.009455"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.004727" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006180" length="0.009455"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.004727"/><mass value="0.01000"/><inertia ixx="3.5756e-07" ixy="0" ixz="0" iyy="3.5756e-07" iyz="0" izz="3.5756e-07"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003456" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006912"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003456" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.006912"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003456"/><mass value="0.00400"/><inertia ixx="7.6440e-08" ixy="0" ixz="0" iyy="7.6440e-08" iyz="0" izz="7.6440e-08"/></inertial>
  </link>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.001829 0.058279 -0.014575" rpy="0.599933 -0.356375 -0.753290"/>
    <axis xyz="0.577692 0.213425 -0.787859"/>
    <limit lower="-1.14694" upper="0.39753" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.040096 0.011357 -0.026324" rpy="2.620264 -0.907325 -2.787702"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.99556" upper="0.16629" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 -0.000000 0.029854" rpy="0.759099 1.158773 -2.998527"/>
    <axis xyz="0.396373 0.520791 0.756085"/>
    <limit lower="-1.24497" upper="0.04712" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="1.02603" offset="-0.17349"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.017286 0.007560 -0.057063" rpy="-2.657441 0.299402 -0.045862"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.39753" upper="1.14694" effort="2" velocity="4"/>
    <mimic joint="f0_j1" multiplier="-1.0" offset="0"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.039843" rpy="-1.359473 -0.639026 -1.286155"/>
    <axis xyz="0.225402 0.365069 0.903282"/>
    <limit lower="0.00624" upper="0.77243" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="0.021054 -0.027704 0.005943" rpy="1.167540 -1.127358 1.017664"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06823" upper="0.91558" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j4" type="revolute">
    <parent link="f1_l3"/><child link="f1_l4"/>
    <origin xyz="0.000000 0.000000 0.016364" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.11871" upper="0.81015" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l4"/><child link="f1_pad"/>
    <origin xyz="0.000000 -0.000000 0.009455" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
