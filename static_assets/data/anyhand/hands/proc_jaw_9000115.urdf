<?xml version="1.0"?>
<robot name="proc_jaw_9000115">
  <link name="palm">
    <visual><origin xyz="-0.017075 -0.007449 0.000180" rpy="-1.560515 -0.349778 1.978659"/><geometry><box size="0.153338 0.042379 0.037260"/></geometry></visual>
    <collision><origin xyz="-0.017075 -0.007449 0.000180" rpy="-1.560515 -0.349778 1.978659"/><geometry><box size="0.153338 0.042379 0.037260"/></geometry></collision>
    <inertial><origin xyz="-0.017075 -0.007449 0.000180"/><mass value="0.30000"/><inertia ixx="7.0538e-04" ixy="0" ixz="0" iyy="7.0538e-04" iyz="0" izz="7.0538e-04"/></inertial>
  </link>
  <link name="jaw_a">
    <visual><origin xyz="-0.011637 -0.019576 -0.004963" rpy="-2.575623 -1.315756 -2.688097"/><geometry><box size="0.016394 0.015015 0.046617"/></geometry></visual>
    <collision><origin xyz="-0.011637 -0.019576 -0.004963" rpy="-2.575623 -1.315756 -2.688097"/><geometry><box size="0.016394 0.015015 0.046617"/></geometry></collision>
    <inertial><origin xyz="-0.011637 -0.019576 -0.004963"/><mass value="0.03000"/><inertia ixx="6.5194e-06" ixy="0" ixz="0" iyy="6.5194e-06" iyz="0" izz="6.5194e-06"/></inertial>
  </link>
  <link name="jaw_b">
    <visual><origin xyz="0.009864 0.002842 0.020926" rpy="-0.456056 0.002039 -1.286088"/><geometry><box size="0.016394 0.015015 0.046617"/></geometry></visual>
    <collision><origin xyz="0.009864 0.002842 0.020926" rpy="-0.456056 0.002039 -1.286088"/><geometry><box size="0.016394 0.015015 0.046617"/></geometry></collision>
    <inertial><origin xyz="0.009864 0.002842 0.020926"/><mass value="0.03000"/><inertia ixx="6.5194e-06" ixy="0" ixz="0" iyy="6.5194e-06" iyz="0" izz="6.5194e-06"/></inertial>
  </link>
  <joint name="jaw_a_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_a"/>
    <origin xyz="-0.038609 -0.007100 0.003628" rpy="0.081357 0.528724 -0.549713"/>
    <axis xyz="-0.836236 0.531420 -0.135284"/>
    <limit lower="0.00000" upper="0.03869" effort="2" velocity="4"/>
  </joint>
  <joint name="jaw_b_joint" type="prismatic">
    <parent link="palm"/><child link="jaw_b"/>
    <origin xyz="-0.017105 -0.056867 -0.016148" rpy="1.375403 0.588317 -1.700642"/>
    <axis xyz="0.861402 0.253033 -0.440409"/>
    <limit lower="-0.03869" upper="-0.00000" effort="2" velocity="4"/>
    <mimic joint="jaw_a_joint" multiplier="1.00000" offset="-0.03869"/>
  </joint>
</robot>
