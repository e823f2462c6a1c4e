<?xml version="1.0"?>
<robot name="proc_opposed_9000347">
  <link name="post">
    <visual><origin xyz="0.001757 -0.017637 -0.018910" rpy="-2.413824 0.214187 3.006690"/><geometry><cylinder radius="0.021498" length="0.051836"/></geometry></visual>
    <collision><origin xyz="0.001757 -0.017637 -0.018910" rpy="-2.413824 0.214187 3.006690"/><geometry><cylinder radius="0.021498" length="0.051836"/></geometry></collision>
    <inertial><origin xyz="0.001757 -0.017637 -0.018910"/><mass value="0.50000"/><inertia ixx="5.3740e-04" ixy="0" ixz="0" iyy="5.3740e-04" iyz="0" izz="5.3740e-04"/></inertial>
  </link>
  <link name="wrist0"/>
  <link name="wrist1"/>
  <link name="palm">
    <visual><origin xyz="0.000000 0.000000 0.023440" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078170 0.087362 0.046880"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.023440" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.078170 0.087362 0.046880"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.023440"/><mass value="0.30000"/><inertia ixx="2.2897e-04" ixy="0" ixz="0" iyy="2.2897e-04" iyz="0" izz="2.2897e-04"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.171188 1.106919 -2.393269"/><geometry><sphere radius="0.010227"/></geometry></visual>
    <collision><origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.171188 1.106919 -2.393269"/><geometry><sphere radius="0.010227"/></geometry></collision>
    <inertial><origin xyz="-0.000000 -0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.0917e-07" ixy="0" ixz="0" iyy="2.0917e-07" iyz="0" izz="2.0917e-07"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="0.000000 0.000000 0.025978" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020453 0.020453 0.051956"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025978" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.020453 0.020453 0.051956"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025978"/><mass value="0.01000"/><inertia ixx="2.6994e-06" ixy="0" ixz="0" iyy="2.6994e-06" iyz="0" izz="2.6994e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.022320" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018817 0.018817 0.044640"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.022320" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.018817 0.018817 0.044640"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.022320"/><mass value="0.01000"/><inertia ixx="1.9927e-06" ixy="0" ixz="0" iyy="1.9927e-06" iyz="0" izz="1.9927e-06"/></inertial>
  </link>
  <link name="f0_tip"/>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0917e-07" ixy="0" ixz="0" iyy="2.0917e-07" iyz="0" izz="2.0917e-07"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.027142 0.006214 -0.001761" rpy="1.702866 -1.071008 1.679787"/><geometry><cylinder radius="0.010227" length="0.055800"/></geometry></visual>
    <collision><origin xyz="0.027142 0.006214 -0.001761" rpy="1.702866 -1.071008 1.679787"/><geometry><cylinder radius="0.010227" length="0.055800"/></geometry></collision>
    <inertial><origin xyz="0.027142 0.006214 -0.001761"/><mass value="0.01000"/><inertia ixx="1.2455e-05" ixy="0" ixz="0" iyy="1.2455e-05" iyz="0" izz="1.2455e-05"/></inertial>
  </link>
  <link name="f1_l2">
    <visual><origin xyz="0.000000 0.000000 0.025081" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018817 0.018817 0.050162"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.025081" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.018817 0.018817 0.050162"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.025081"/><mass value="0.01000"/><inertia ixx="2.5162e-06" ixy="0" ixz="0" iyy="2.5162e-06" iyz="0" izz="2.5162e-06"/></inertial>
  </link>
  <link name="f1_tip"/>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0917e-07" ixy="0" ixz="0" iyy="2.0917e-07" iyz="0" izz="2.0917e-07"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000000 0.000000 0.036482" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020453 0.020453 0.072964"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.036482" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.020453 0.020453 0.072964"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.036482"/><mass value="0.01000"/><inertia ixx="5.3238e-06" ixy="0" ixz="0" iyy="5.3238e-06" iyz="0" izz="5.3238e-06"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.000000 -0.000000 0.012059" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012059"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.012059" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.012059"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.012059"/><mass value="0.01000"/><inertia ixx="5.8165e-07" ixy="0" ixz="0" iyy="5.8165e-07" iyz="0" izz="5.8165e-07"/></inertial>
  </link>
  <link name="f2_tip"/>
  <link name="f3_spread">
    <visual><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 -0.000000" rpy="0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 -0.000000"/><mass value="0.00500"/><inertia ixx="2.0917e-07" ixy="0" ixz="0" iyy="2.0917e-07" iyz="0" izz="2.0917e-07"/></inertial>
  </link>
  <link name="f3_l1">
    <visual><origin xyz="0.006310 0.002250 0.014320" rpy="0.239291 0.369946 0.936066"/><geometry><cylinder radius="0.010227" length="0.031620"/></geometry></visual>
    <collision><origin xyz="0.006310 0.002250 0.014320" rpy="0.239291 0.369946 0.936066"/><geometry><cylinder radius="0.010227" length="0.031620"/></geometry></collision>
    <inertial><origin xyz="0.006310 0.002250 0.014320"/><mass value="0.01000"/><inertia ixx="3.9993e-06" ixy="0" ixz="0" iyy="3.9993e-06" iyz="0" izz="3.9993e-06"/></inertial>
  </link>
  <link name="f3_l2">
    <visual><origin xyz="0.009086 0.001013 0.003742" rpy="-1.108749 0.555039 -1.203163"/><geometry><box size="0.018817 0.018817 0.019756"/></geometry></visual>
    <collision><origin xyz="0.009086 0.001013 0.003742" rpy="-1.108749 0.555039 -1.203163"/><geometry><box size="0.018817 0.018817 0.019756"/></geometry></collision>
    <inertial><origin xyz="0.009086 0.001013 0.003742"/><mass value="0.01000"/><inertia ixx="3.9031e-07" ixy="0" ixz="0" iyy="3.9031e-07" iyz="0" izz="3.9031e-07"/></inertial>
  </link>
  <link name="f3_l3">
    <visual><origin xyz="0.000000 0.000000 0.007446" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017181 0.017181 0.014893"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007446" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.017181 0.017181 0.014893"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007446"/><mass value="0.01000"/><inertia ixx="2.9518e-07" ixy="0" ixz="0" iyy="2.9518e-07" iyz="0" izz="2.9518e-07"/></inertial>
  </link>
  <link name="f3_l4">
    <visual><origin xyz="0.000000 -0.000000 0.006665" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015545 0.015545 0.013330"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.006665" rpy="0.000000 -0.000000 0.000000"/><geometry><box size="0.015545 0.015545 0.013330"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.006665"/><mass value="0.01000"/><inertia ixx="2.4164e-07" ixy="0" ixz="0" iyy="2.4164e-07" iyz="0" izz="2.4164e-07"/></inertial>
  </link>
  <link name="f3_tip"/>
  <link name="f4_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="-0.000000 -0.000000 0.000000"/><geometry><sphere radius="0.010227"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="2.0917e-07" ixy="0" ixz="0" iyy="2.0917e-07" iyz="0" izz="2.0917e-07"/></inertial>
  </link>
  <link name="f4_l1">
    <visual><origin xyz="-0.003782 0.002082 -0.018796" rpy="2.942412 0.107006 -1.587335"/><geometry><box size="0.020453 0.020453 0.038570"/></geometry></visual>
    <collision><origin xyz="-0.003782 0.002082 -0.018796" rpy="2.942412 0.107006 -1.587335"/><geometry><box size="0.020453 0.020453 0.038570"/></geometry></collision>
    <inertial><origin xyz="-0.003782 0.002082 -0.018796"/><mass value="0.01000"/><inertia ixx="1.4877e-06" ixy="0" ixz="0" iyy="1.4877e-06" iyz="0" izz="1.4877e-06"/></inertial>
  </link>
  <link name="f4_l2">
    <visual><origin xyz="-0.008164 -0.012687 0.010726" rpy="0.951496 0.058989 -0.613775"/><geometry><box size="0.018817 0.018817 0.037022"/></geometry></visual>
    <collision><origin xyz="-0.008164 -0.012687 0.010726" rpy="0.951496 0.058989 -0.613775"/><geometry><box size="0.018817 0.018817 0.037022"/></geometry></collision>
    <inertial><origin xyz="-0.008164 -0.012687 0.010726"/><mass value="0.01000"/><inertia ixx="1.3707e-06" ixy="0" ixz="0" iyy="1.3707e-06" iyz="0" izz="1.3707e-06"/></inertial>
  </link>
  <link name="f4_l3">
    <visual><origin xyz="0.000000 -0.000000 0.008990" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008590" length="0.017980"/></geometry></visual>
    <collision><origin xyz="0.000000 -0.000000 0.008990" rpy="-0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.008590" length="0.017980"/></geometry></collision>
    <inertial><origin xyz="0.000000 -0.000000 0.008990"/><mass value="0.01000"/><inertia ixx="1.2931e-06" ixy="0" ixz="0" iyy="1.2931e-06" iyz="0" izz="1.2931e-06"/></inertial>
  </link>
  <link name="f4_l4">
    <visual><origin xyz="0.000000 0.000000 0.007802" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015545 0.015545 0.015604"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.007802" rpy="-0.000000 -0.000000 0.000000"/><geometry><box size="0.015545 0.015545 0.015604"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.007802"/><mass value="0.01000"/><inertia ixx="2.4349e-07" ixy="0" ixz="0" iyy="2.4349e-07" iyz="0" izz="2.4349e-07"/></inertial>
  </link>
  <link name="f4_tip"/>
  <joint name="wrist0_joint" type="revolute">
    <parent link="post"/><child link="wrist0"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-2.413824 0.214187 3.006690"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="wrist1_joint" type="revolute">
    <parent link="wrist0"/><child link="wrist1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.50000" upper="0.50000" effort="2" velocity="4"/>
  </joint>
  <joint name="palm_joint" type="fixed">
    <parent link="wrist1"/><child link="palm"/>
    <origin xyz="0.000000 0.000000 -0.002000" rpy="3.141593 -0.000000 -1.570796"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="-0.024858 0.029455 0.059107" rpy="-1.321187 -0.222184 1.913618"/>
    <axis xyz="-0.371820 0.911838 -0.174072"/>
    <limit lower="0.00000" upper="0.36650" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 -0.000000 -0.000000" rpy="-1.171188 1.106919 -2.393269"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.26495" upper="0.38395" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.051956" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.27028" upper="-0.08974" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_tip_joint" type="fixed">
    <parent link="f0_l2"/><child link="f0_tip"/>
    <origin xyz="0.000000 0.000000 0.044640" rpy="-0.783381 0.869851 2.852576"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.000000 0.029455 0.059107" rpy="-0.000606 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="0.00000" upper="0.27581" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 -0.000000 0.000000" rpy="1.846914 -1.337188 1.797935"/>
    <axis xyz="0.052129 -0.476396 -0.877684"/>
    <limit lower="-1.55691" upper="0.38269" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j2" type="revolute">
    <parent link="f1_l1"/><child link="f1_l2"/>
    <origin xyz="0.054284 0.012428 -0.003522" rpy="1.702866 -1.071008 1.679787"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-1.14592" upper="0.24676" effort="2" velocity="4"/>
    <mimic joint="f1_j1" multiplier="0.66647" offset="-0.05829"/>
  </joint>
  <joint name="f1_tip_joint" type="fixed">
    <parent link="f1_l2"/><child link="f1_tip"/>
    <origin xyz="0.000000 0.000000 0.050162" rpy="0.532357 1.063023 2.994389"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.024858 0.029455 0.059107" rpy="-0.099866 -0.000000 0.000000"/>
    <axis xyz="0.000000 0.000000 -1.000000"/>
    <limit lower="-0.34602" upper="0.34602" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.00000" upper="2.09440" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.000000 0.000000 0.072964" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-2.99042" upper="-0.67350" effort="2" velocity="4"/>
    <mimic joint="f2_j1" multiplier="-1.05850" offset="-0.72350"/>
  </joint>
  <joint name="f2_tip_joint" type="fixed">
    <parent link="f2_l2"/><child link="f2_tip"/>
    <origin xyz="0.000000 -0.000000 0.024117" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f3_spread_joint" type="revolute">
    <parent link="palm"/><child link="f3_spread"/>
    <origin xyz="-0.024858 -0.029455 0.059107" rpy="-0.249605 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.22785" upper="0.22785" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j1" type="revolute">
    <parent link="f3_spread"/><child link="f3_l1"/>
    <origin xyz="0.000000 0.000000 -0.000000" rpy="0.155837 -0.410575 -0.923596"/>
    <axis xyz="0.552844 0.750755 -0.361565"/>
    <limit lower="-0.39063" upper="0.96218" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j2" type="revolute">
    <parent link="f3_l1"/><child link="f3_l2"/>
    <origin xyz="0.012621 0.004500 0.028641" rpy="0.950965 -0.890078 0.970136"/>
    <axis xyz="0.305454 -0.793091 -0.526976"/>
    <limit lower="-0.07820" upper="0.88299" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j3" type="revolute">
    <parent link="f3_l2"/><child link="f3_l3"/>
    <origin xyz="0.018171 0.002025 0.007485" rpy="-1.108749 0.555039 -1.203163"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.65281" upper="0.13086" effort="2" velocity="4"/>
  </joint>
  <joint name="f3_j4" type="revolute">
    <parent link="f3_l3"/><child link="f3_l4"/>
    <origin xyz="0.000000 -0.000000 0.014893" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.93937" upper="-0.13943" effort="2" velocity="4"/>
    <mimic joint="f3_j3" multiplier="0.89316" offset="-0.30631"/>
  </joint>
  <joint name="f3_tip_joint" type="fixed">
    <parent link="f3_l4"/><child link="f3_tip"/>
    <origin xyz="0.000000 0.000000 0.013330" rpy="0.000000 -0.000000 0.000000"/>
  </joint>
  <joint name="f4_spread_joint" type="revolute">
    <parent link="palm"/><child link="f4_spread"/>
    <origin xyz="0.024858 -0.029455 0.059107" rpy="-0.101703 -0.000000 3.141593"/>
    <axis xyz="0.000000 0.000000 1.000000"/>
    <limit lower="-0.25334" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j1" type="revolute">
    <parent link="f4_spread"/><child link="f4_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="3.031284 0.197387 -1.587566"/>
    <axis xyz="-0.016443 -0.994144 -0.106801"/>
    <limit lower="-0.16224" upper="0.59472" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j2" type="revolute">
    <parent link="f4_l1"/><child link="f4_l2"/>
    <origin xyz="-0.007564 0.004164 -0.037592" rpy="2.024494 -0.429223 -1.899105"/>
    <axis xyz="-0.816057 0.574956 0.058955"/>
    <limit lower="-0.61552" upper="-0.01552" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j3" type="revolute">
    <parent link="f4_l2"/><child link="f4_l3"/>
    <origin xyz="-0.016328 -0.025374 0.021453" rpy="0.951496 0.058989 -0.613775"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.12824" upper="0.52388" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_j4" type="revolute">
    <parent link="f4_l3"/><child link="f4_l4"/>
    <origin xyz="0.000000 -0.000000 0.017980" rpy="-0.000000 -0.000000 0.000000"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.59778" upper="0.06223" effort="2" velocity="4"/>
  </joint>
  <joint name="f4_tip_joint" type="fixed">
    <parent link="f4_l4"/><child link="f4_tip"/>
    <origin xyz="0.000000 0.000000 0.015604" rpy="-0.000000 -0.000000 0.000000"/>
  </joint>
</robot>
