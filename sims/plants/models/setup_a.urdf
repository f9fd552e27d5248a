<?xml version="1.0"?>
<!-- Setup A (Sec. 2, Fig. 2): two bodies on parallel prismatic joints of a fixed base.
     motor:        the servomotor's rotor inertia reflected through the ball screw, on the y axis
                   (horizontal, so the stage's incline, expressed as a tilted gravity vector in the
                   stage frame, does not act on it);
     end_effector: carriage, nut, screw (reflected), force sensor and grip, on the x axis.
     The belt between them is a spring applied every physics step (sims/setup_a.py); masses here
     are placeholders that SetupA overwrites from its parameters. No collision shapes: nothing
     touches anything. -->
<robot name="setup_a">
  <link name="base">
    <inertial>
      <mass value="0"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="motor">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="end_effector">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="motor_joint" type="prismatic">
    <parent link="base"/>
    <child link="motor"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="1e9" velocity="1e9"/>
  </joint>
  <joint name="end_effector_joint" type="prismatic">
    <parent link="base"/>
    <child link="end_effector"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="1e9" velocity="1e9"/>
  </joint>
</robot>
