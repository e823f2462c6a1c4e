<?xml version="1.0"?>
<robot name="proc_row_9000313">
  <link name="world"/>
  <link name="palm">
    <visual><origin xyz="0.015642 0.030167 -0.028388" rpy="2.329269 0.370607 2.993839"/><geometry><box size="0.078883 0.015750 0.088558"/></geometry></visual>
    <collision><origin xyz="0.015642 0.030167 -0.028388" rpy="2.329269 0.370607 2.993839"/><geometry><box size="0.078883 0.015750 0.088558"/></geometry></collision>
    <inertial><origin xyz="0.015642 0.030167 -0.028388"/><mass value="0.30000"/><inertia ixx="2.3527e-04" ixy="0" ixz="0" iyy="2.3527e-04" iyz="0" izz="2.3527e-04"/></inertial>
  </link>
  <link name="th_l1">
    <visual><origin xyz="-0.011116 0.007924 0.016256" rpy="-0.689743 -0.120632 0.806665"/><geometry><cylinder radius="0.007164" length="0.042456"/></geometry></visual>
    <collision><origin xyz="-0.011116 0.007924 0.016256" rpy="-0.689743 -0.120632 0.806665"/><geometry><cylinder radius="0.007164" length="0.042456"/></geometry></collision>
    <inertial><origin xyz="-0.011116 0.007924 0.016256"/><mass value="0.01000"/><inertia ixx="7.2100e-06" ixy="0" ixz="0" iyy="7.2100e-06" iyz="0" izz="7.2100e-06"/></inertial>
  </link>
  <link name="th_l2">
    <visual><origin xyz="-0.008226 0.010369 -0.004525" rpy="3.043195 -1.239719 2.345481"/><geometry><box size="0.013181 0.013181 0.027975"/></geometry></visual>
    <collision><origin xyz="-0.008226 0.010369 -0.004525" rpy="3.043195 -1.239719 2.345481"/><geometry><box size="0.013181 0.013181 0.027975"/></geometry></collision>
    <inertial><origin xyz="-0.008226 0.010369 -0.004525"/><mass value="0.01000"/><inertia ixx="7.8263e-07" ixy="0" ixz="0" iyy="7.8263e-07" iyz="0" izz="7.8263e-07"/></inertial>
  </link>
  <link name="f0_spread">
    <visual><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.445543 0.191327 0.752371"/><geometry><sphere radius="0.006512"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.000000" rpy="-2.445543 0.191327 0.752371"/><geometry><sphere radius="0.006512"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.4823e-08" ixy="0" ixz="0" iyy="8.4823e-08" iyz="0" izz="8.4823e-08"/></inertial>
  </link>
  <link name="f0_l1">
    <visual><origin xyz="-0.000000 0.000000 0.015843" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006512" length="0.031686"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.015843" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.006512" length="0.031686"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.015843"/><mass value="0.01000"/><inertia ixx="4.0160e-06" ixy="0" ixz="0" iyy="4.0160e-06" iyz="0" izz="4.0160e-06"/></inertial>
  </link>
  <link name="f0_l2">
    <visual><origin xyz="0.000000 0.000000 0.015604" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005991" length="0.031208"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.015604" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005991" length="0.031208"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.015604"/><mass value="0.01000"/><inertia ixx="3.8957e-06" ixy="0" ixz="0" iyy="3.8957e-06" iyz="0" izz="3.8957e-06"/></inertial>
  </link>
  <link name="f0_l3">
    <visual><origin xyz="-0.000000 0.000000 0.007654" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005470" length="0.015308"/></geometry></visual>
    <collision><origin xyz="-0.000000 0.000000 0.007654" rpy="0.000000 -0.000000 0.000000"/><geometry><cylinder radius="0.005470" length="0.015308"/></geometry></collision>
    <inertial><origin xyz="-0.000000 0.000000 0.007654"/><mass value="0.01000"/><inertia ixx="9.3729e-07" ixy="0" ixz="0" iyy="9.3729e-07" iyz="0" izz="9.3729e-07"/></inertial>
  </link>
  <link name="f1_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006512"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006512"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.4823e-08" ixy="0" ixz="0" iyy="8.4823e-08" iyz="0" izz="8.4823e-08"/></inertial>
  </link>
  <link name="f1_l1">
    <visual><origin xyz="0.040343 -0.004636 0.018704" rpy="-1.048415 -0.576325 -1.989216"/><geometry><box size="0.013025 0.013025 0.089419"/></geometry></visual>
    <collision><origin xyz="0.040343 -0.004636 0.018704" rpy="-1.048415 -0.576325 -1.989216"/><geometry><box size="0.013025 0.013025 0.089419"/></geometry></collision>
    <inertial><origin xyz="0.040343 -0.004636 0.018704"/><mass value="0.01000"/><inertia ixx="7.9957e-06" ixy="0" ixz="0" iyy="7.9957e-06" iyz="0" izz="7.9957e-06"/></inertial>
  </link>
  <link name="f1_pad">
    <visual><origin xyz="-0.000057 -0.001882 0.002029" rpy="0.744154 -0.086293 0.063197"/><geometry><sphere radius="0.005536"/></geometry></visual>
    <collision><origin xyz="-0.000057 -0.001882 0.002029" rpy="0.744154 -0.086293 0.063197"/><geometry><sphere radius="0.005536"/></geometry></collision>
    <inertial><origin xyz="-0.000057 -0.001882 0.002029"/><mass value="0.00400"/><inertia ixx="4.9028e-08" ixy="0" ixz="0" iyy="4.9028e-08" iyz="0" izz="4.9028e-08"/></inertial>
  </link>
  <link name="f2_spread">
    <visual><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006512"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.000000" rpy="0.000000 0.000000 0.000000"/><geometry><sphere radius="0.006512"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.000000"/><mass value="0.00500"/><inertia ixx="8.4823e-08" ixy="0" ixz="0" iyy="8.4823e-08" iyz="0" izz="8.4823e-08"/></inertial>
  </link>
  <link name="f2_l1">
    <visual><origin xyz="0.000710 0.001734 0.013421" rpy="0.130670 -0.046636 3.093582"/><geometry><box size="0.013025 0.013025 0.027102"/></geometry></visual>
    <collision><origin xyz="0.000710 0.001734 0.013421" rpy="0.130670 -0.046636 3.093582"/><geometry><box size="0.013025 0.013025 0.027102"/></geometry></collision>
    <inertial><origin xyz="0.000710 0.001734 0.013421"/><mass value="0.01000"/><inertia ixx="7.3451e-07" ixy="0" ixz="0" iyy="7.3451e-07" iyz="0" izz="7.3451e-07"/></inertial>
  </link>
  <link name="f2_l2">
    <visual><origin xyz="0.005079 0.006323 -0.007802" rpy="-3.103901 0.804129 -2.195229"/><geometry><box size="0.011983 0.011983 0.022507"/></geometry></visual>
    <collision><origin xyz="0.005079 0.006323 -0.007802" rpy="-3.103901 0.804129 -2.195229"/><geometry><box size="0.011983 0.011983 0.022507"/></geometry></collision>
    <inertial><origin xyz="0.005079 0.006323 -0.007802"/><mass value="0.01000"/><inertia ixx="5.0658e-07" ixy="0" ixz="0" iyy="5.0658e-07" iyz="0" izz="5.0658e-07"/></inertial>
  </link>
  <link name="f2_l3">
    <visual><origin xyz="0.003627 0.000379 -0.010440" rpy="-2.808470 0.045133 -1.596342"/><geometry><cylinder radius="0.005470" length="0.022118"/></geometry></visual>
    <collision><origin xyz="0.003627 0.000379 -0.010440" rpy="-2.808470 0.045133 -1.596342"/><geometry><cylinder radius="0.005470" length="0.022118"/></geometry></collision>
    <inertial><origin xyz="0.003627 0.000379 -0.010440"/><mass value="0.01000"/><inertia ixx="1.9567e-06" ixy="0" ixz="0" iyy="1.9567e-06" iyz="0" izz="1.9567e-06"/></inertial>
  </link>
  <link name="f2_l4">
    <visual><origin xyz="0.000000 0.000000 0.006931" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.004949" length="0.013862"/></geometry></visual>
    <collision><origin xyz="0.000000 0.000000 0.006931" rpy="0.000000 0.000000 0.000000"/><geometry><cylinder radius="0.004949" length="0.013862"/></geometry></collision>
    <inertial><origin xyz="0.000000 0.000000 0.006931"/><mass value="0.01000"/><inertia ixx="7.6864e-07" ixy="0" ixz="0" iyy="7.6864e-07" iyz="0" izz="7.6864e-07"/></inertial>
  </link>
  <link name="f2_pad">
    <visual><origin xyz="0.002739 -0.000062 -0.000391" rpy="1.779168 0.818853 1.701228"/><geometry><sphere radius="0.005536"/></geometry></visual>
    <collision><origin xyz="0.002739 -0.000062 -0.000391" rpy="1.779168 0.818853 1.701228"/><geometry><sphere radius="0.005536"/></geometry></collision>
    <inertial><origin xyz="0.002739 -0.000062 -0.000391"/><mass value="0.00400"/><inertia ixx="4.9028e-08" ixy="0" ixz="0" iyy="4.9028e-08" iyz="0" izz="4.9028e-08"/></inertial>
  </link>
  <joint name="world_joint" type="fixed">
    <parent link="world"/><child link="palm"/>
    <origin xyz="-0.046861 0.004148 -0.127752" rpy="1.907913 0.637338 1.018788"/>
  </joint>
  <joint name="th_j1" type="revolute">
    <parent link="palm"/><child link="th_l1"/>
    <origin xyz="0.045040 -0.003177 -0.022730" rpy="2.187926 -0.324509 1.321594"/>
    <axis xyz="0.686882 0.716737 0.120339"/>
    <limit lower="-0.07640" upper="1.03540" effort="2" velocity="4"/>
  </joint>
  <joint name="th_j2" type="revolute">
    <parent link="th_l1"/><child link="th_l2"/>
    <origin xyz="-0.022232 0.015847 0.032513" rpy="2.232566 1.317325 2.839103"/>
    <axis xyz="0.227378 -0.232303 -0.945693"/>
    <limit lower="-1.32277" upper="0.08018" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_spread_joint" type="revolute">
    <parent link="palm"/><child link="f0_spread"/>
    <origin xyz="0.058076 0.063557 -0.051867" rpy="-1.423413 -0.432933 3.130244"/>
    <axis xyz="0.435389 -0.643566 -0.629491"/>
    <limit lower="-0.29295" upper="0.29295" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j1" type="revolute">
    <parent link="f0_spread"/><child link="f0_l1"/>
    <origin xyz="-0.000000 0.000000 0.000000" rpy="-2.445543 0.191327 0.752371"/>
    <axis xyz="-1.000000 0.000000 0.000000"/>
    <limit lower="-0.84180" upper="0.00299" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j2" type="revolute">
    <parent link="f0_l1"/><child link="f0_l2"/>
    <origin xyz="0.000000 0.000000 0.031686" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="0.09663" upper="0.91321" effort="2" velocity="4"/>
  </joint>
  <joint name="f0_j3" type="revolute">
    <parent link="f0_l2"/><child link="f0_l3"/>
    <origin xyz="0.000000 0.000000 0.031208" rpy="0.000000 -0.000000 0.000000"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.18078" upper="0.93640" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_spread_joint" type="revolute">
    <parent link="palm"/><child link="f1_spread"/>
    <origin xyz="0.034647 0.064521 -0.063752" rpy="2.309823 0.414259 2.943014"/>
    <axis xyz="0.000000 -1.000000 0.000000"/>
    <limit lower="-0.46811" upper="-0.00000" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_j1" type="revolute">
    <parent link="f1_spread"/><child link="f1_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="-0.242947 -1.125186 2.482317"/>
    <axis xyz="-0.340685 -0.766138 0.544947"/>
    <limit lower="0.08775" upper="1.63433" effort="2" velocity="4"/>
  </joint>
  <joint name="f1_pad_joint" type="fixed">
    <parent link="f1_l1"/><child link="f1_pad"/>
    <origin xyz="0.080687 -0.009271 0.037408" rpy="-1.744166 -0.655247 -2.077634"/>
  </joint>
  <joint name="f2_spread_joint" type="revolute">
    <parent link="palm"/><child link="f2_spread"/>
    <origin xyz="0.010344 0.069448 -0.071907" rpy="2.314271 0.404880 2.954184"/>
    <axis xyz="0.000000 1.000000 0.000000"/>
    <limit lower="-0.41556" upper="0.41556" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j1" type="revolute">
    <parent link="f2_spread"/><child link="f2_l1"/>
    <origin xyz="0.000000 0.000000 0.000000" rpy="0.128459 -0.052445 -3.100008"/>
    <axis xyz="-0.997762 0.047940 0.046619"/>
    <limit lower="-0.02467" upper="0.63728" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j2" type="revolute">
    <parent link="f2_l1"/><child link="f2_l2"/>
    <origin xyz="0.001421 0.003467 0.026842" rpy="2.441844 -0.330638 1.061279"/>
    <axis xyz="0.405586 0.562827 0.720226"/>
    <limit lower="-0.64152" upper="0.15819" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j3" type="revolute">
    <parent link="f2_l2"/><child link="f2_l3"/>
    <origin xyz="0.010159 0.012646 -0.015603" rpy="0.784665 0.185364 -0.390197"/>
    <axis xyz="0.025517 0.998656 0.045117"/>
    <limit lower="-0.63255" upper="0.12856" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_j4" type="revolute">
    <parent link="f2_l3"/><child link="f2_l4"/>
    <origin xyz="0.007254 0.000758 -0.020880" rpy="-2.808470 0.045133 -1.596342"/>
    <axis xyz="1.000000 0.000000 0.000000"/>
    <limit lower="-0.03893" upper="0.69114" effort="2" velocity="4"/>
  </joint>
  <joint name="f2_pad_joint" type="fixed">
    <parent link="f2_l4"/><child link="f2_pad"/>
    <origin xyz="0.000000 0.000000 0.013862" rpy="-2.983298 -1.427212 2.240637"/>
  </joint>
</robot>
