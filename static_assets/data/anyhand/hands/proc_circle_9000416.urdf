<?xml version="1.0"?>
<robot name="proc_circle_9000416">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.037177" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012275" length="0.074354"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.037177" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.012275" length="0.074354"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.037177"/><mass value="0.50000"/><inertia ixx="1.1057e-03" ixy="0" ixz="0" iyy="1.1057e-03" iyz="0" izz="1.1057e-03"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="-0.013489 0.000935 -0.006650" rpy="2.120371 -0.564411 -1.956653"/><geometry><cylinder radius="0.040557" length="0.030136"/></geometry></visual>
    <collision><origin xyz="-0.013489 0.000935 -0.006650" rpy="2.120371 -0.564411 -1.956653"/><geometry><cylinder radius="0.040557" length="0.030136"/></geometry></collision>
    <inertial><origin xyz="-0.013489 0.000935 -0.006650"/><mass value="0.30000"/><inertia ixx="1.9738e-04" ixy="0" ixz="0" iyy="1.9738e-04" iyz="0" izz="1.9738e-04"/></inertial>
  </link>
  <link name="back_plate">
    <visual><origin xyz="0.003567 -0.000588 0.001712" rpy="-0.114501 1.125518 -0.290067"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></visual>
    <collision><origin xyz="0.003567 -0.000588 0.001712" rpy="-0.114501 1.125518 -0.290067"/><geometry><box size="0.030000 0.030000 0.004000"/></geometry></collision>
    <inertial><origin xyz="0.003567 -0.000588 0.001712"/><mass value="0.02000"/><inertia ixx="1.8000e-06" ixy="0" ixz="0" iyy="1.8000e-06" iyz="0" izz="1.8000e-06"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.053529" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008390" length="0.107057"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.053529" rpy="-0.000000 0.000000 -0.000000"/><geometry><cylinder radius="0.008390" length="0.107057"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.053529"/><mass value="0.01000"/><inertia ixx="4.5845e-05" ixy="0" ixz="0" iyy="4.5845e-05" iyz="0" izz="4.5845e-05"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 0.000000 0.031517" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016779 0.016779 0.063033"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.031517" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.016779 0.016779 0.063033"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.031517"/><mass value="0.01000"/><inertia ixx="3.9732e-06" ixy="0" ixz="0" iyy="3.9732e-06" iyz="0" izz="3.9732e-06"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.008336 -0.006175 -0.012207" rpy="2.462564 -0.204333 0.686884"/><geometry><cylinder radius="0.007719" length="0.032040"/></geometry></visual>
    <collision><origin xyz="0.008336 -0.006175 -0.012207" rpy="2.462564 -0.204333 0.686884"/><geometry><cylinder radius="0.007719" length="0.032040"/></geometry></collision>
    <inertial><origin xyz="0.008336 -0.006175 -0.012207"/><mass value="0.01000"/><inertia ixx="4.1063e-06" ixy="0" ixz="0" iyy="4.1063e-06" iyz="0" izz="4.1063e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.139743 -1.108887 0.794496"/>
  </joint>
  <joint name="back_plate_joint" type="fixed">
    <parent link="palm"/><child link="back_plate"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.524859 0.002933 -0.166598"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="-0.046567 -0.012561 0.000865" rpy="2.053834 0.570665 -1.318847"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.47276" upper="0.40201" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l1"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.107057" rpy="2.218776 -0.053275 0.116969"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.026662 0.019862 -0.034953" rpy="-2.168135 -0.663991 1.896599"/>
    <axis xyz="-1.000000 0.000000 -0.000000"/>
    <limit lower="-2.09440" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.000000 0.000000 0.063033" rpy="-2.673247 -0.547265 0.480786"/>
    <axis xyz="-0.757140 -0.620939 -0.202914"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.016672 -0.012351 -0.024414" rpy="2.462564 -0.204333 0.686884"/>
  </joint>
</robot>
