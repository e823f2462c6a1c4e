<?xml version="1.0"?>
<robot name="proc_opposed_9000538">
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.018625" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070629 0.097889 0.037250"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018625" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.070629 0.097889 0.037250"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018625"/><mass value="0.30000"/><inertia ixx="2.8747e-04" ixy="0" ixz="0" iyy="2.8747e-04" iyz="0" izz="2.8747e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.039664" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018746 0.018746 0.079328"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.039664" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018746 0.018746 0.079328"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.039664"/><mass value="0.01000"/><inertia ixx="6.2929e-06" ixy="0" ixz="0" iyy="6.2929e-06" iyz="0" izz="6.2929e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.030585 0.003725 -0.013600" rpy="1.996547 0.211328 1.786816"/><geometry><box size="0.018746 0.018746 0.067358"/></geometry></visual>
    <collision><origin xyz="0.030585 0.003725 -0.013600" rpy="1.996547 0.211328 1.786816"/><geometry><box size="0.018746 0.018746 0.067358"/></geometry></collision>
    <inertial><origin xyz="0.030585 0.003725 -0.013600"/><mass value="0.01000"/><inertia ixx="4.5370e-06" ixy="0" ixz="0" iyy="4.5370e-06" iyz="0" izz="4.5370e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.005508 0.001359 -0.008945" rpy="-2.576413 -0.007358 1.340419"/><geometry><cylinder radius="0.008623" length="0.021185"/></geometry></visual>
    <collision><origin xyz="-0.005508 0.001359 -0.008945" rpy="-2.576413 -0.007358 1.340419"/><geometry><cylinder radius="0.008623" length="0.021185"/></geometry></collision>
    <inertial><origin xyz="-0.005508 0.001359 -0.008945"/><mass value="0.01000"/><inertia ixx="1.7952e-06" ixy="0" ixz="0" iyy="1.7952e-06" iyz="0" izz="1.7952e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.001725 -0.001698 -0.003164" rpy="-2.803039 -0.569634 -2.942373"/><geometry><sphere radius="0.007967"/></geometry></visual>
    <collision><origin xyz="-0.001725 -0.001698 -0.003164" rpy="-2.803039 -0.569634 -2.942373"/><geometry><sphere radius="0.007967"/></geometry></collision>
    <inertial><origin xyz="-0.001725 -0.001698 -0.003164"/><mass value="0.00400"/><inertia ixx="1.0156e-07" ixy="0" ixz="0" iyy="1.0156e-07" iyz="0" izz="1.0156e-07"/></inertial>
  </link>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.035571 0.000000 -0.048623" rpy="3.126903 -0.000000 -1.570796"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.23861" upper="0.38025" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.079328" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="0.035571 0.000000 -0.048623" rpy="-0.119842 0.994434 -0.394728"/>
    <axis xyz="0.209575 -0.955029 0.209758"/>
    <limit lower="-1.04717" upper="0.48065" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.061170 0.007449 -0.027200" rpy="-1.883996 -1.108467 2.091113"/>
    <axis xyz="-0.228338 -0.973554 -0.007358"/>
    <limit lower="-1.24901" upper="0.01965" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_pad"/>
    <origin xyz="-0.011016 0.002719 -0.017890" rpy="-0.141513 -0.586582 -1.890216"/>
  </joint>
</robot>
