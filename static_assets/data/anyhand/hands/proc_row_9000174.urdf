<?xml version="1.0"?>
<robot name="proc_row_9000174">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.047655" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.065096 0.030045 0.095309"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.047655" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.065096 0.030045 0.095309"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.047655"/><mass value="0.30000"/><inertia ixx="2.7252e-04" ixy="0" ixz="0" iyy="2.7252e-04" iyz="0" izz="2.7252e-04"/></inertial>
  </link>
  <link name="finger_mount">
    <visual><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007000" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012000 0.012000 0.012000"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007000"/><mass value="0.01000"/><inertia ixx="1.4400e-07" ixy="0" ixz="0" iyy="1.4400e-07" iyz="0" izz="1.4400e-07"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="0.015828 -0.004052 -0.007747" rpy="2.022278 0.190193 1.411607"/><geometry><cylinder radius="0.006973" length="0.036165"/></geometry></visual>
    <collision><origin xyz="0.015828 -0.004052 -0.007747" rpy="2.022278 0.190193 1.411607"/><geometry><cylinder radius="0.006973" length="0.036165"/></geometry></collision>
    <inertial><origin xyz="0.015828 -0.004052 -0.007747"/><mass value="0.01000"/><inertia ixx="5.2315e-06" ixy="0" ixz="0" iyy="5.2315e-06" iyz="0" izz="5.2315e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.016247" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012830 0.012830 0.032493"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.016247" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012830 0.012830 0.032493"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.016247"/><mass value="0.01000"/><inertia ixx="1.0558e-06" ixy="0" ixz="0" iyy="1.0558e-06" iyz="0" izz="1.0558e-06"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.000187 0.007570 0.004015" rpy="1.049172 -0.347962 -2.923404"/><geometry><cylinder radius="0.005857" length="0.017142"/></geometry></visual>
    <collision><origin xyz="-0.000187 0.007570 0.004015" rpy="1.049172 -0.347962 -2.923404"/><geometry><cylinder radius="0.005857" length="0.017142"/></geometry></collision>
    <inertial><origin xyz="-0.000187 0.007570 0.004015"/><mass value="0.01000"/><inertia ixx="1.1754e-06" ixy="0" ixz="0" iyy="1.1754e-06" iyz="0" izz="1.1754e-06"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.023089" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012678 0.012678 0.046178"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.023089" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.012678 0.012678 0.046178"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.023089"/><mass value="0.01000"/><inertia ixx="2.1324e-06" ixy="0" ixz="0" iyy="2.1324e-06" iyz="0" izz="2.1324e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.020932 0.008981 -0.002480" rpy="-1.691177 0.448126 -1.217852"/><geometry><box size="0.011664 0.011664 0.045824"/></geometry></visual>
    <collision><origin xyz="0.020932 0.008981 -0.002480" rpy="-1.691177 0.448126 -1.217852"/><geometry><box size="0.011664 0.011664 0.045824"/></geometry></collision>
    <inertial><origin xyz="0.020932 0.008981 -0.002480"/><mass value="0.01000"/><inertia ixx="2.0998e-06" ixy="0" ixz="0" iyy="2.0998e-06" iyz="0" izz="2.0998e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="0.019044 -0.002915 0.041442" rpy="2.251209 1.018842 -2.949636"/>
  </joint>
  <joint name="finger_mount_joint" type="fixed">
    <parent link="palm"/><child link="finger_mount"/>
    <origin xyz="0.000000 0.015022 0.028593" rpy="-1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="finger_mount"/><child link="th_l1"/>
    <origin xyz="-0.025981 0.013374 -0.047413" rpy="1.225693 0.708025 2.494865"/>
    <axis xyz="-0.155660 -0.969552 0.189049"/>
    <limit lower="-0.83751" upper="0.19732" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="0.031657 -0.008104 -0.015494" rpy="2.022278 0.190193 1.411607"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.82088" upper="0.22547" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="0.91449" offset="-0.00498"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="0.000000 0.000000 0.032493" rpy="1.083162 0.021797 2.733803"/>
    <axis xyz="-0.917781 -0.203489 0.340983"/>
    <limit lower="-0.17925" upper="0.84469" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.89284" offset="0.04692"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.000374 0.015140 0.008030" rpy="1.586622 -0.225009 0.841949"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="finger_mount"/><child link="f0_l1"/>
    <origin xyz="0.000000 -0.075056 -0.019302" rpy="1.570796 -0.000000 -0.035097"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.17683" upper="0.06310" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.046178" rpy="1.840197 -1.152008 -0.698066"/>
    <axis xyz="-0.311532 0.845706 0.433277"/>
    <limit lower="-1.26349" upper="0.06815" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.041864 0.017962 -0.004960" rpy="-1.691177 0.448126 -1.217852"/>
  </joint>
</robot>
