<?xml version="1.0"?>
<!--
  A three-fingered hand after the BarrettHand (paper Fig. 1-3): a palm, two
  fingers (f1, f2) that rotate about the palm axis on a spread joint each
  (commanded as one spread angle, f1 = +s, f2 = -s), and a fixed thumb (f3).
  Every finger has one flexion joint.  Hand frame: origin on the mounting
  flange, +z along the approach direction (out of the palm), finger mounts on
  the palm face at z = 0.05 m.  Finger length 0.09 m (mount to tip).

  Flexion q: the finger points along +z at q = 0; q > 0 curls it towards the
  palm axis, q < 0 opens it outwards.  The fingertip of a finger with mount m
  and closing direction d (unit, horizontal) is m + 0.09 (cos q z + sin q d);
  twin/hand.py uses exactly this closed form.

  The hand has no collision shapes: which cloth it holds is decided by the
  grip rule in twin/hand.py (nodes inside the closing fingers' volume), not by
  finger contacts (PyBullet's soft-body/multibody contact cannot hold cloth).
-->
<robot name="three_finger_hand">
  <material name="steel"><color rgba="0.55 0.57 0.60 1"/></material>
  <material name="dark"><color rgba="0.20 0.20 0.22 1"/></material>

  <link name="palm">
    <inertial><origin xyz="0 0 0.025"/><mass value="0.5"/>
      <inertia ixx="0.0004" iyy="0.0004" izz="0.0004" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.025"/><geometry><cylinder radius="0.048" length="0.05"/></geometry>
      <material name="steel"/></visual>
  </link>

  <!-- f1: mount (+0.035, +0.025), closing direction -x rotated by +spread -->
  <link name="f1_base">
    <inertial><mass value="0.02"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="f1_spread" type="revolute">
    <parent link="palm"/><child link="f1_base"/>
    <origin xyz="0.035 0.025 0.05"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="1.8" effort="10" velocity="3"/>
  </joint>
  <link name="f1">
    <inertial><origin xyz="0 0 0.045"/><mass value="0.05"/>
      <inertia ixx="3e-5" iyy="3e-5" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.045"/><geometry><box size="0.02 0.024 0.09"/></geometry>
      <material name="dark"/></visual>
  </link>
  <joint name="f1_flex" type="revolute">
    <parent link="f1_base"/><child link="f1"/>
    <!-- axis = z x d with d = (-1, 0, 0): (0, -1, 0) -->
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.0" upper="1.2" effort="10" velocity="3"/>
  </joint>

  <!-- f2: mount (+0.035, -0.025), closing direction -x rotated by -spread -->
  <link name="f2_base">
    <inertial><mass value="0.02"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="f2_spread" type="revolute">
    <parent link="palm"/><child link="f2_base"/>
    <origin xyz="0.035 -0.025 0.05"/><axis xyz="0 0 -1"/>
    <limit lower="0" upper="1.8" effort="10" velocity="3"/>
  </joint>
  <link name="f2">
    <inertial><origin xyz="0 0 0.045"/><mass value="0.05"/>
      <inertia ixx="3e-5" iyy="3e-5" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.045"/><geometry><box size="0.02 0.024 0.09"/></geometry>
      <material name="dark"/></visual>
  </link>
  <joint name="f2_flex" type="revolute">
    <parent link="f2_base"/><child link="f2"/>
    <origin xyz="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-1.0" upper="1.2" effort="10" velocity="3"/>
  </joint>

  <!-- f3 (thumb): mount (-0.035, 0), closing direction +x, no spread -->
  <link name="f3">
    <inertial><origin xyz="0 0 0.045"/><mass value="0.05"/>
      <inertia ixx="3e-5" iyy="3e-5" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.045"/><geometry><box size="0.02 0.024 0.09"/></geometry>
      <material name="dark"/></visual>
  </link>
  <joint name="f3_flex" type="revolute">
    <parent link="palm"/><child link="f3"/>
    <!-- axis = z x d with d = (1, 0, 0): (0, 1, 0) -->
    <origin xyz="-0.035 0 0.05"/><axis xyz="0 1 0"/>
    <limit lower="-1.0" upper="1.2" effort="10" velocity="3"/>
  </joint>
</robot>
