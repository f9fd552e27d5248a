<?xml version="1.0"?>
<!-- Setup B (Sec. 2, 5.2): the first three joints of a MOTOMAN-HP3J-like arm, each an elastic joint
     of a motor rotor and a link on the same axis, coupled by a torsional spring that sims/setup_b.py
     applies every physics step.

     No public HP3J model exists. Geometry: base height 0.330 m and upper arm 0.260 m as the MOTOMAN
     GP4 description of ros-industrial's motoman repository (opw parameters c1, c2); the forearm to
     the grip is 0.270 m so that upper arm + forearm = 0.53 m, the HP3J's 532 mm reach (its wrist
     joints 3-5 are held still and belong to the forearm's mass). Masses (chosen, summing with a 10 kg
     base to about the HP3J's 27 kg): turret 5.0 kg, upper arm 3.0 kg, forearm with wrist 2.5 kg,
     force sensor and grip 0.4 kg. Inertias about each centre of mass: slender rods
     m L^2 / 12 across, a little along (they satisfy the triangle inequality, which Bullet needs).

     Joints: S (joint_0, yaw about z), L (joint_1, pitch about y) and U (joint_2, pitch about y); at
     zero the arm points straight up. The rotors are separate bodies on their own axes from the base,
     each carrying its reflected inertia N^2 J_m about its axis (set by SetupB from the config): the
     usual reduced model of elastic joints (Spong 1987), which neglects the rotors' gyroscopic
     coupling with the links. No collision shapes: nothing touches anything. -->
<robot name="setup_b">
  <link name="base">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
  </link>

  <link name="turret">
    <inertial>
      <origin xyz="0 0 0.15"/>
      <mass value="5.0"/>
      <inertia ixx="0.04" ixy="0" ixz="0" iyy="0.04" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="joint_0" type="revolute">
    <parent link="base"/><child link="turret"/>
    <origin xyz="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="1e6" velocity="1e3"/>
  </joint>

  <link name="upper_arm">
    <inertial>
      <origin xyz="0 0 0.13"/>
      <mass value="3.0"/>
      <inertia ixx="0.0169" ixy="0" ixz="0" iyy="0.0169" iyz="0" izz="0.003"/>
    </inertial>
  </link>
  <joint name="joint_1" type="revolute">
    <parent link="turret"/><child link="upper_arm"/>
    <origin xyz="0 0 0.330"/><axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="1e6" velocity="1e3"/>
  </joint>

  <link name="forearm">
    <inertial>
      <origin xyz="0 0 0.12"/>
      <mass value="2.5"/>
      <inertia ixx="0.0152" ixy="0" ixz="0" iyy="0.0152" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="joint_2" type="revolute">
    <parent link="upper_arm"/><child link="forearm"/>
    <origin xyz="0 0 0.260"/><axis xyz="0 1 0"/>
    <limit lower="-3.14" upper="3.14" effort="1e6" velocity="1e3"/>
  </joint>

  <link name="grip">
    <inertial>
      <origin xyz="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0003" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0003"/>
    </inertial>
  </link>
  <joint name="grip_joint" type="fixed">
    <parent link="forearm"/><child link="grip"/>
    <origin xyz="0 0 0.270"/>
  </joint>

  <!-- Rotors: placeholders for the reflected inertias (overwritten by SetupB). -->
  <link name="rotor_0">
    <inertial><mass value="0.01"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="rotor_joint_0" type="revolute">
    <parent link="base"/><child link="rotor_0"/>
    <origin xyz="1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="1e6" velocity="1e3"/>
  </joint>
  <link name="rotor_1">
    <inertial><mass value="0.01"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="rotor_joint_1" type="revolute">
    <parent link="base"/><child link="rotor_1"/>
    <origin xyz="2 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="1e6" velocity="1e3"/>
  </joint>
  <link name="rotor_2">
    <inertial><mass value="0.01"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="rotor_joint_2" type="revolute">
    <parent link="base"/><child link="rotor_2"/>
    <origin xyz="3 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3.14" upper="3.14" effort="1e6" velocity="1e3"/>
  </joint>
</robot>
