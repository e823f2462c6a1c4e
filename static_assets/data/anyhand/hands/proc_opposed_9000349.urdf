<?xml version="1.0"?>
<robot name="proc_opposed_9000349">
  <link name="palm">
    <visual><origin xyz="-0.009091 -0.003964 -0.002422" rpy="2.316324 1.213601 -0.446499"/><geometry><box size="0.084179 0.079011 0.020419"/></geometry></visual>
    <collision><origin xyz="-0.009091 -0.003964 -0.002422" rpy="2.316324 1.213601 -0.446499"/><geometry><box size="0.084179 0.079011 0.020419"/></geometry></collision>
    <inertial><origin xyz="-0.009091 -0.003964 -0.002422"/><mass value="0.30000"/><inertia ixx="2.1259e-04" ixy="0" ixz="0" iyy="2.1259e-04" iyz="0" izz="2.1259e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.027688 0.007810 0.001408" rpy="-0.881428 -1.493859 0.607960"/><geometry><box size="0.018172 0.018172 0.057606"/></geometry></visual>
    <collision><origin xyz="-0.027688 0.007810 0.001408" rpy="-0.881428 -1.493859 0.607960"/><geometry><box size="0.018172 0.018172 0.057606"/></geometry></collision>
    <inertial><origin xyz="-0.027688 0.007810 0.001408"/><mass value="0.01000"/><inertia ixx="3.3185e-06" ixy="0" ixz="0" iyy="3.3185e-06" iyz="0" izz="3.3185e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.007694" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016719 0.016719 0.015388"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007694" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016719 0.016719 0.015388"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007694"/><mass value="0.01000"/><inertia ixx="2.7951e-07" ixy="0" ixz="0" iyy="2.7951e-07" iyz="0" izz="2.7951e-07"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.000000 0.000000 0.007626" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015265 0.015265 0.015253"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007626" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015265 0.015265 0.015253"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007626"/><mass value="0.01000"/><inertia ixx="2.3301e-07" ixy="0" ixz="0" iyy="2.3301e-07" iyz="0" izz="2.3301e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.019461 0.026769 -0.030785" rpy="2.977897 0.808874 -2.423856"/><geometry><cylinder radius="0.009086" length="0.090401"/></geometry></visual>
    <collision><origin xyz="0.019461 0.026769 -0.030785" rpy="2.977897 0.808874 -2.423856"/><geometry><cylinder radius="0.009086" length="0.090401"/></geometry></collision>
    <inertial><origin xyz="0.019461 0.026769 -0.030785"/><mass value="0.01000"/><inertia ixx="3.2689e-05" ixy="0" ixz="0" iyy="3.2689e-05" iyz="0" izz="3.2689e-05"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_l1">
    <visual><origin xyz="-0.021999 -0.007703 0.007414" rpy="0.813198 -1.113948 -0.530143"/><geometry><cylinder radius="0.009086" length="0.048919"/></geometry></visual>
    <collision><origin xyz="-0.021999 -0.007703 0.007414" rpy="0.813198 -1.113948 -0.530143"/><geometry><cylinder radius="0.009086" length="0.048919"/></geometry></collision>
    <inertial><origin xyz="-0.021999 -0.007703 0.007414"/><mass value="0.01000"/><inertia ixx="9.5724e-06" ixy="0" ixz="0" iyy="9.5724e-06" iyz="0" izz="9.5724e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.014287" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016719 0.016719 0.028573"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.014287" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016719 0.016719 0.028573"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.014287"/><mass value="0.01000"/><inertia ixx="8.1644e-07" ixy="0" ixz="0" iyy="8.1644e-07" iyz="0" izz="8.1644e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.000000 -0.000000 0.011102" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007632" length="0.022203"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.011102" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.007632" length="0.022203"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.011102"/><mass value="0.01000"/><inertia ixx="1.9719e-06" ixy="0" ixz="0" iyy="1.9719e-06" iyz="0" izz="1.9719e-06"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.019781 0.020912 0.009718" rpy="0.470316 -1.203795 -1.311898"/><geometry><box size="0.018172 0.018172 0.060764"/></geometry></visual>
    <collision><origin xyz="-0.019781 0.020912 0.009718" rpy="0.470316 -1.203795 -1.311898"/><geometry><box size="0.018172 0.018172 0.060764"/></geometry></collision>
    <inertial><origin xyz="-0.019781 0.020912 0.009718"/><mass value="0.01000"/><inertia ixx="3.6923e-06" ixy="0" ixz="0" iyy="3.6923e-06" iyz="0" izz="3.6923e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.000000 0.000000 0.016382" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016719 0.016719 0.032764"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.016382" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.016719 0.016719 0.032764"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.016382"/><mass value="0.01000"/><inertia ixx="1.0735e-06" ixy="0" ixz="0" iyy="1.0735e-06" iyz="0" izz="1.0735e-06"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.007676" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007676"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007676" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007676"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007676"/><mass value="0.01000"/><inertia ixx="2.3569e-07" ixy="0" ixz="0" iyy="2.3569e-07" iyz="0" izz="2.3569e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.322839 0.259810 1.917008"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.026419 0.029004 -0.031505" rpy="-1.754223 -1.297452 -2.905708"/>
    <axis xyz="-0.063089 -0.043903 -0.997042"/>
    <limit lower="-0.93473" upper="0.26013" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.055377 0.015620 0.002816" rpy="-0.881428 -1.493859 0.607960"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.98589" upper="0.11318" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.015388" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.34671" upper="0.09547" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.015253" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.026419 -0.029004 -0.031505" rpy="-0.672801 0.498267 0.633525"/>
    <axis xyz="0.520011 0.454007 0.723510"/>
    <limit lower="-1.03888" upper="0.32524" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_tip"/>
    <origin xyz="0.038922 0.053539 -0.061571" rpy="2.977897 0.808874 -2.423856"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="finger_mount"/><child link="f2_l1"/>
    <origin xyz="0.026419 0.029004 -0.031505" rpy="2.220160 -1.084740 2.189416"/>
    <axis xyz="0.380571 -0.223056 0.897447"/>
    <limit lower="-0.21355" upper="1.01683" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="-0.043998 -0.015406 0.014829" rpy="0.813198 -1.113948 -0.530143"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.05968" upper="1.69596" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="1.24862" offset="0.37632"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.000000 -0.000000 0.028573" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.28115" upper="0.83584" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.82656" offset="-0.05464"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l3"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.022203" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="finger_mount"/><child link="f3_l1"/>
    <origin xyz="0.026419 -0.029004 -0.031505" rpy="-2.044688 -0.906530 0.149569"/>
    <axis xyz="-0.091863 0.346860 -0.933408"/>
    <limit lower="-0.65339" upper="0.16289" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.039563 0.041825 0.019436" rpy="0.470316 -1.203795 -1.311898"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09366" upper="0.69937" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.000000 0.000000 0.032764" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.16300" upper="0.90276" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l3"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.015352" rpy="1.049119 -0.120313 1.353610"/>
  </joint>
</robot>
