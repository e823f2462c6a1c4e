<?xml version="1.0"?>
<robot name="proc_row_9000327">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.083716" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022986" length="0.167432"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.083716" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.022986" length="0.167432"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.083716"/><mass value="0.50000"/><inertia ixx="5.6067e-03" ixy="0" ixz="0" iyy="5.6067e-03" iyz="0" izz="5.6067e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.049480" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081233 0.021728 0.098961"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.049480" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.081233 0.021728 0.098961"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.049480"/><mass value="0.30000"/><inertia ixx="2.9380e-04" ixy="0" ixz="0" iyy="2.9380e-04" iyz="0" izz="2.9380e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.000000 0.000000 0.014591" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015591 0.015591 0.029182"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.014591" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015591 0.015591 0.029182"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.014591"/><mass value="0.01000"/><inertia ixx="8.5162e-07" ixy="0" ixz="0" iyy="8.5162e-07" iyz="0" izz="8.5162e-07"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.000000 0.000000 0.012834" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014343 0.014343 0.025668"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.012834" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.014343 0.014343 0.025668"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.012834"/><mass value="0.01000"/><inertia ixx="6.5884e-07" ixy="0" ixz="0" iyy="6.5884e-07" iyz="0" izz="6.5884e-07"/></inertial>
  </link>
  <link name="th_l3">
    <visual><origin xyz="-0.001649 0.003713 0.001974" rpy="0.997248 0.634361 -3.089276"/><geometry><box size="0.013096 0.013096 0.009035"/></geometry></visual>
    <collision><origin xyz="-0.001649 0.003713 0.001974" rpy="0.997248 0.634361 -3.089276"/><geometry><box size="0.013096 0.013096 0.009035"/></geometry></collision>
    <inertial><origin xyz="-0.001649 0.003713 0.001974"/><mass value="0.01000"/><inertia ixx="1.7151e-07" ixy="0" ixz="0" iyy="1.7151e-07" iyz="0" izz="1.7151e-07"/></inertial>
  </link>
  <link name="th_tip"/>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.023287" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007087" length="0.046574"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023287" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.007087" length="0.046574"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023287"/><mass value="0.01000"/><inertia ixx="8.6764e-06" ixy="0" ixz="0" iyy="8.6764e-06" iyz="0" izz="8.6764e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.004613 -0.005675 0.008312" rpy="0.718647 -0.071588 0.764131"/><geometry><cylinder radius="0.006520" length="0.022144"/></geometry></visual>
    <collision><origin xyz="0.004613 -0.005675 0.008312" rpy="0.718647 -0.071588 0.764131"/><geometry><cylinder radius="0.006520" length="0.022144"/></geometry></collision>
    <inertial><origin xyz="0.004613 -0.005675 0.008312"/><mass value="0.01000"/><inertia ixx="1.9614e-06" ixy="0" ixz="0" iyy="1.9614e-06" iyz="0" izz="1.9614e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.001268 0.004661 -0.006274" rpy="-2.538949 0.277320 -0.644443"/><geometry><sphere radius="0.007917"/></geometry></visual>
    <collision><origin xyz="0.001268 0.004661 -0.006274" rpy="-2.538949 0.277320 -0.644443"/><geometry><sphere radius="0.007917"/></geometry></collision>
    <inertial><origin xyz="0.001268 0.004661 -0.006274"/><mass value="0.01000"/><inertia ixx="2.5075e-07" ixy="0" ixz="0" iyy="2.5075e-07" iyz="0" izz="2.5075e-07"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.029688 -0.012864" rpy="1.570796 -0.000000 0.000000"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="-0.033862 -0.029173 0.016451" rpy="-1.570796 -0.000000 2.589440"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.97482" upper="0.06632" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.000000 0.000000 0.029182" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.01503" upper="1.46079" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-1.29257" offset="0.15076"/>
  </joint>
  <joint name="th_j3" type="revolute">
    <parent link="th_l2"/><child link="th_l3"/>
    <origin xyz="-0.000000 0.000000 0.025668" rpy="1.082126 0.373711 -2.613921"/>
    <axis xyz="-0.804349 -0.042119 -0.592663"/>
    <limit lower="0.00144" upper="1.08239" effort="2" velocity="4"/>
    <mimic joint="th_j1" multiplier="-0.94218" offset="0.11393"/>
  </joint>
  <joint name="th_tip_joint" type="fixed">
    <parent link="th_l3"/><child link="th_tip"/>
    <origin xyz="-0.003298 0.007427 0.003949" rpy="0.997248 0.634361 -3.089276"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.000000 0.001484 0.108047" rpy="0.000000 -0.080868 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09420" upper="0.73640" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.046574" rpy="-0.599049 -0.429768 -0.656435"/>
    <axis xyz="0.720135 0.690137 0.071527"/>
    <limit lower="-0.17644" upper="0.63032" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.009226 -0.011351 0.016625" rpy="3.111442 0.233310 0.136418"/>
    <axis xyz="-0.768890 0.577800 0.273779"/>
    <limit lower="-0.82019" upper="0.12913" effort="2" velocity="4"/>
    <mimic joint="f0_j2" multiplier="-1.05274" offset="-0.10662"/>
  </joint>
</robot>
