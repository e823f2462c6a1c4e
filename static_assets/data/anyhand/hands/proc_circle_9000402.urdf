<?xml version="1.0"?>
<robot name="proc_circle_9000402">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="-0.011953 0.005272 -0.001949" rpy="-1.747441 0.574373 1.058752"/><geometry><cylinder radius="0.056315" length="0.026417"/></geometry></visual>
    <collision><origin xyz="-0.011953 0.005272 -0.001949" rpy="-1.747441 0.574373 1.058752"/><geometry><cylinder radius="0.056315" length="0.026417"/></geometry></collision>
    <inertial><origin xyz="-0.011953 0.005272 -0.001949"/><mass value="0.30000"/><inertia ixx="3.8056e-04" ixy="0" ixz="0" iyy="3.8056e-04" iyz="0" izz="3.8056e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.003114 0.013376 0.002532" rpy="1.127800 -1.133995 -2.506862"/><geometry><box size="0.018598 0.018598 0.027931"/></geometry></visual>
    <collision><origin xyz="-0.003114 0.013376 0.002532" rpy="1.127800 -1.133995 -2.506862"/><geometry><box size="0.018598 0.018598 0.027931"/></geometry></collision>
    <inertial><origin xyz="-0.003114 0.013376 0.002532"/><mass value="0.01000"/><inertia ixx="7.8014e-07" ixy="0" ixz="0" iyy="7.8014e-07" iyz="0" izz="7.8014e-07"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="-0.000000 0.000000 0.009732" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008555" length="0.019463"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.009732" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008555" length="0.019463"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.009732"/><mass value="0.01000"/><inertia ixx="1.5153e-06" ixy="0" ixz="0" iyy="1.5153e-06" iyz="0" izz="1.5153e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.002487 0.005186 -0.001096" rpy="1.784176 0.485803 -2.593706"/><geometry><box size="0.015623 0.015623 0.011711"/></geometry></visual>
    <collision><origin xyz="-0.002487 0.005186 -0.001096" rpy="1.784176 0.485803 -2.593706"/><geometry><box size="0.015623 0.015623 0.011711"/></geometry></collision>
    <inertial><origin xyz="-0.002487 0.005186 -0.001096"/><mass value="0.01000"/><inertia ixx="2.4407e-07" ixy="0" ixz="0" iyy="2.4407e-07" iyz="0" izz="2.4407e-07"/></inertial>
  </link>
  <link name="f0_l4">
    <visual><origin xyz="0.000000 -0.000000 0.005236" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014135 0.014135 0.010472"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.005236" rpy="0.000000 -0.000000 -0.000000"/><geometry><box size="0.014135 0.014135 0.010472"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.005236"/><mass value="0.01000"/><inertia ixx="1.9979e-07" ixy="0" ixz="0" iyy="1.9979e-07" iyz="0" izz="1.9979e-07"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="-0.000000 0.000000 0.021933" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009299" length="0.043866"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.021933" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.009299" length="0.043866"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.021933"/><mass value="0.01000"/><inertia ixx="7.6968e-06" ixy="0" ixz="0" iyy="7.6968e-06" iyz="0" izz="7.6968e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016322" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008555" length="0.032643"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016322" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.008555" length="0.032643"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016322"/><mass value="0.01000"/><inertia ixx="4.2623e-06" ixy="0" ixz="0" iyy="4.2623e-06" iyz="0" izz="4.2623e-06"/></inertial>
  </link>
  <link name="f1_l3">
    <visual><origin xyz="-0.000000 0.000000 0.011788" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007811" length="0.023577"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.011788" rpy="0.000000 -0.000000 -0.000000"/><geometry><cylinder radius="0.007811" length="0.023577"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.011788"/><mass value="0.01000"/><inertia ixx="2.2234e-06" ixy="0" ixz="0" iyy="2.2234e-06" iyz="0" izz="2.2234e-06"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.086741 0.089471 -0.023942" rpy="3.048190 0.216491 -2.957600"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="1.305651 -0.972807 1.376194"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="-0.003449 -0.040870 -0.037716" rpy="-1.688604 -0.396472 -2.033239"/>
    <axis xyz="-0.340648 -0.250848 0.906110"/>
    <limit lower="-0.30556" upper="0.55065" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="-0.006228 0.026753 0.005065" rpy="1.127800 -1.133995 -2.506862"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00937" upper="0.85737" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.019463" rpy="1.779142 0.438595 -2.556717"/>
    <axis xyz="-0.754863 -0.460618 -0.466918"/>
    <limit lower="-0.04022" upper="0.70268" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j4" type="revolute">
    <parent link="f0_l3"/><child link="f0_l4"/>
    <origin xyz="-0.004973 0.010373 -0.002193" rpy="1.784176 0.485803 -2.593706"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.60053" upper="0.00565" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l4"/><child link="f0_tip"/>
    <origin xyz="-0.000000 0.000000 0.010472" rpy="0.000000 -0.000000 -0.000000"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="finger_mount"/><child link="f1_l1"/>
    <origin xyz="-0.001213 0.040997 -0.037716" rpy="2.925805 0.000000 -3.112023"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.88375" upper="0.35511" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.043866" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.06065" upper="0.69185" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j3" type="revolute">
    <parent link="f1_l2"/><child link="f1_l3"/>
    <origin xyz="-0.000000 0.000000 0.032643" rpy="0.000000 -0.000000 -0.000000"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.75532" upper="0.18127" effort="2" velocity="4"/>
  </joint>
</robot>
