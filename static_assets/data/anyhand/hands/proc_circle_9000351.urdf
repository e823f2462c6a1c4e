<?xml version="1.0"?>
<robot name="proc_circle_9000351">
  <link name="post">
    <visual><origin xyz="0.000000 0.000000 0.032838" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023652" length="0.065675"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.032838" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.023652" length="0.065675"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.032838"/><mass value="0.50000"/><inertia ixx="8.6265e-04" ixy="0" ixz="0" iyy="8.6265e-04" iyz="0" izz="8.6265e-04"/></inertial>
  </link>
  <link name="palm">
    <visual><origin xyz="0.006985 0.002890 -0.017488" rpy="-2.876618 0.313935 -2.028378"/><geometry><box size="0.089594 0.089594 0.038104"/></geometry></visual>
    <collision><origin xyz="0.006985 0.002890 -0.017488" rpy="-2.876618 0.313935 -2.028378"/><geometry><box size="0.089594 0.089594 0.038104"/></geometry></collision>
    <inertial><origin xyz="0.006985 0.002890 -0.017488"/><mass value="0.30000"/><inertia ixx="2.4081e-04" ixy="0" ixz="0" iyy="2.4081e-04" iyz="0" izz="2.4081e-04"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 -0.000000 0.018168" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009200" length="0.036337"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.018168" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.009200" length="0.036337"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.018168"/><mass value="0.01000"/><inertia ixx="5.2814e-06" ixy="0" ixz="0" iyy="5.2814e-06" iyz="0" izz="5.2814e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.013600 -0.009333 -0.005217" rpy="-1.919302 -0.488400 -2.003336"/><geometry><box size="0.016928 0.016928 0.034600"/></geometry></visual>
    <collision><origin xyz="0.013600 -0.009333 -0.005217" rpy="-1.919302 -0.488400 -2.003336"/><geometry><box size="0.016928 0.016928 0.034600"/></geometry></collision>
    <inertial><origin xyz="0.013600 -0.009333 -0.005217"/><mass value="0.01000"/><inertia ixx="1.1971e-06" ixy="0" ixz="0" iyy="1.1971e-06" iyz="0" izz="1.1971e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="0.006077 0.009998 -0.004223" rpy="-2.492979 1.130680 -1.419582"/><geometry><sphere radius="0.012439"/></geometry></visual>
    <collision><origin xyz="0.006077 0.009998 -0.004223" rpy="-2.492979 1.130680 -1.419582"/><geometry><sphere radius="0.012439"/></geometry></collision>
    <inertial><origin xyz="0.006077 0.009998 -0.004223"/><mass value="0.01000"/><inertia ixx="6.1890e-07" ixy="0" ixz="0" iyy="6.1890e-07" iyz="0" izz="6.1890e-07"/></inertial>
  </link>
  <link name="f0_pad">
    <visual><origin xyz="0.000000 -0.000000 0.003910" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007820"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.003910" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.007820"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.003910"/><mass value="0.00400"/><inertia ixx="9.7844e-08" ixy="0" ixz="0" iyy="9.7844e-08" iyz="0" izz="9.7844e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.000000 -0.000000 0.026183" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009200" length="0.052367"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.026183" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.009200" length="0.052367"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.026183"/><mass value="0.01000"/><inertia ixx="1.0969e-05" ixy="0" ixz="0" iyy="1.0969e-05" iyz="0" izz="1.0969e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.018498" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016928 0.016928 0.036995"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.018498" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.016928 0.016928 0.036995"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.018498"/><mass value="0.01000"/><inertia ixx="1.3686e-06" ixy="0" ixz="0" iyy="1.3686e-06" iyz="0" izz="1.3686e-06"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.002320 0.011477 0.004051" rpy="1.106402 0.752496 2.612299"/><geometry><cylinder radius="0.009200" length="0.024781"/></geometry></visual>
    <collision><origin xyz="0.002320 0.011477 0.004051" rpy="1.106402 0.752496 2.612299"/><geometry><cylinder radius="0.009200" length="0.024781"/></geometry></collision>
    <inertial><origin xyz="0.002320 0.011477 0.004051"/><mass value="0.01000"/><inertia ixx="2.4564e-06" ixy="0" ixz="0" iyy="2.4564e-06" iyz="0" izz="2.4564e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="-0.000000 -0.000000 0.010718" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016928 0.016928 0.021435"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 0.010718" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.016928 0.016928 0.021435"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 0.010718"/><mass value="0.01000"/><inertia ixx="4.5948e-07" ixy="0" ixz="0" iyy="4.5948e-07" iyz="0" izz="4.5948e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="-0.007872 0.006931 -0.001304" rpy="1.789082 0.964595 -2.112372"/><geometry><box size="0.015456 0.015456 0.021138"/></geometry></visual>
    <collision><origin xyz="-0.007872 0.006931 -0.001304" rpy="1.789082 0.964595 -2.112372"/><geometry><box size="0.015456 0.015456 0.021138"/></geometry></collision>
    <inertial><origin xyz="-0.007872 0.006931 -0.001304"/><mass value="0.01000"/><inertia ixx="4.4683e-07" ixy="0" ixz="0" iyy="4.4683e-07" iyz="0" izz="4.4683e-07"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.006298" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013984 0.013984 0.012595"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006298" rpy="-0.000000 0.000000 -0.000000"/><geometry><box size="0.013984 0.013984 0.012595"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006298"/><mass value="0.01000"/><inertia ixx="1.9555e-07" ixy="0" ixz="0" iyy="1.9555e-07" iyz="0" izz="1.9555e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_l1">
    <visual><origin xyz="-0.007091 0.012751 0.016829" rpy="0.174659 0.696252 2.346835"/><geometry><cylinder radius="0.009200" length="0.044546"/></geometry></visual>
    <collision><origin xyz="-0.007091 0.012751 0.016829" rpy="0.174659 0.696252 2.346835"/><geometry><cylinder radius="0.009200" length="0.044546"/></geometry></collision>
    <inertial><origin xyz="-0.007091 0.012751 0.016829"/><mass value="0.01000"/><inertia ixx="7.9375e-06" ixy="0" ixz="0" iyy="7.9375e-06" iyz="0" izz="7.9375e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="-0.004628 -0.009799 0.002718" rpy="1.318792 -0.221764 -0.384637"/><geometry><cylinder radius="0.008464" length="0.022345"/></geometry></visual>
    <collision><origin xyz="-0.004628 -0.009799 0.002718" rpy="1.318792 -0.221764 -0.384637"/><geometry><cylinder radius="0.008464" length="0.022345"/></geometry></collision>
    <inertial><origin xyz="-0.004628 -0.009799 0.002718"/><mass value="0.01000"/><inertia ixx="1.9972e-06" ixy="0" ixz="0" iyy="1.9972e-06" iyz="0" izz="1.9972e-06"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_l1">
    <visual><origin xyz="0.000000 0.000000 0.036166" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018400 0.018400 0.072331"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036166" rpy="0.000000 0.000000 0.000000"/><geometry><box size="0.018400 0.018400 0.072331"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036166"/><mass value="0.01000"/><inertia ixx="5.2318e-06" ixy="0" ixz="0" iyy="5.2318e-06" iyz="0" izz="5.2318e-06"/></inertial>
  </link>
  <link name="f4_pad">
    <visual><origin xyz="0.002523 -0.001042 0.002800" rpy="0.466449 0.640766 0.308415"/><geometry><sphere radius="0.007820"/></geometry></visual>
    <collision><origin xyz="0.002523 -0.001042 0.002800" rpy="0.466449 0.640766 0.308415"/><geometry><sphere radius="0.007820"/></geometry></collision>
    <inertial><origin xyz="0.002523 -0.001042 0.002800"/><mass value="0.00400"/><inertia ixx="9.7844e-08" ixy="0" ixz="0" iyy="9.7844e-08" iyz="0" izz="9.7844e-08"/></inertial>
  </link>
  <joint name="palm_joint" type="fixed">
    <parent link="post"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="-0.163752 0.375358 0.468594"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="palm"/><child link="f0_l1"/>
    <origin xyz="0.016439 -0.021566 -0.050710" rpy="3.057216 -0.359040 -0.126677"/>
    <axis xyz="-1.000000 -0.000000 -0.000000"/>
    <limit lower="-0.90303" upper="0.39354" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 -0.000000 0.036337" rpy="-2.080540 -0.904568 -2.212993"/>
    <axis xyz="0.370170 0.801756 -0.469213"/>
    <limit lower="-0.89654" upper="0.18051" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.027201 -0.018665 -0.010434" rpy="-1.707483 -0.649765 -0.114769"/>
    <axis xyz="0.064179 -0.421183 -0.904702"/>
    <limit lower="-0.02140" upper="0.75933" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_pad_joint" type="fixed">
    <parent link="f0_l3"/><child link="f0_pad"/>
    <origin xyz="0.012155 0.019995 -0.008447" rpy="-2.492979 1.130680 -1.419582"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="palm"/><child link="f1_l1"/>
    <origin xyz="-0.009319 0.006277 -0.056397" rpy="-2.912801 0.125842 -1.475574"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.01138" upper="0.19969" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="-0.000000 0.000000 0.052367" rpy="0.000000 0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.91844" upper="-0.04033" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.64249" offset="-0.21863"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="palm"/><child link="f2_l1"/>
    <origin xyz="0.001583 0.031922 -0.047806" rpy="-1.514544 0.030091 -0.170589"/>
    <axis xyz="-0.630097 0.368587 -0.683463"/>
    <limit lower="-0.39232" upper="0.72235" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.004640 0.022955 0.008102" rpy="1.106402 0.752496 2.612299"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.03982" upper="-0.02156" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-0.82380" offset="-0.39475"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="-0.000000 -0.000000 0.021435" rpy="1.756775 0.840269 -2.026567"/>
    <axis xyz="0.293699 0.488217 0.821818"/>
    <limit lower="-1.13849" upper="0.09065" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.01298" offset="-0.35676"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="-0.015744 0.013862 -0.002608" rpy="1.789082 0.964595 -2.112372"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.04771" upper="0.78106" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="0.65380" offset="0.25879"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_tip"/>
    <origin xyz="0.000000 0.000000 0.012595" rpy="-0.000000 0.000000 -0.000000"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="palm"/><child link="f3_l1"/>
    <origin xyz="0.038259 0.026045 -0.034129" rpy="-2.021138 0.158105 -1.844454"/>
    <axis xyz="-0.537427 0.547582 -0.641346"/>
    <limit lower="-0.48375" upper="1.30798" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="-0.014183 0.025502 0.033658" rpy="-1.159271 1.135498 2.274865"/>
    <axis xyz="-0.904235 0.366033 -0.219951"/>
    <limit lower="-1.31676" upper="0.15304" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l2"/><child link="f3_tip"/>
    <origin xyz="-0.009256 -0.019598 0.005435" rpy="-2.084067 -0.822513 -0.905616"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="palm"/><child link="f4_l1"/>
    <origin xyz="0.040479 -0.010939 -0.039353" rpy="2.855555 -0.350038 0.957147"/>
    <axis xyz="1.000000 0.000000 -0.000000"/>
    <limit lower="-0.46761" upper="1.47503" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_pad_joint" type="fixed">
    <parent link="f4_l1"/><child link="f4_pad"/>
    <origin xyz="0.000000 0.000000 0.072331" rpy="-0.356221 -0.701369 -0.019584"/>
  </joint>
</robot>
