<?xml version="1.0"?>
<!--
  baseplan's model of the Fetch mobile manipulator.

  Written for baseplan. Kinematic numbers (joint origins, axes, limits, velocities) are the facts listed in
  ../shared/reference/fetch_kinematics.md. Collision geometry is our own: boxes and cylinders sized from the
  link extents listed there. No visual meshes. Units m, rad; frames REP 103 (x forward, y left, z up).

  Simplifications (our choices): the wheels, laser and e-stop carry no collision geometry (they lie inside
  the base cylinder); the bellows is rigidly attached to the torso lift link; the head joints and the
  fingers are movable in the file but held fixed by the planner (see RobotModelOptions).
-->
<robot name="fetch">

  <!-- Mobile base: a cylinder of radius 0.29 m, 0.36 m tall; the floor is about 5 mm below base_link. -->
  <link name="base_link">
    <collision>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <geometry><cylinder radius="0.29" length="0.36"/></geometry>
    </collision>
  </link>

  <link name="r_wheel_link"/>
  <joint name="r_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="r_wheel_link"/>
    <origin xyz="0.0012914 -0.18738 0.055325" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="8.85" velocity="17.4"/>
  </joint>

  <link name="l_wheel_link"/>
  <joint name="l_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="l_wheel_link"/>
    <origin xyz="0.0012914 0.18738 0.055325" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="8.85" velocity="17.4"/>
  </joint>

  <!-- Torso: a fixed column on the base and the lifting link that carries the arm and the head. -->
  <link name="torso_fixed_link">
    <collision>
      <origin xyz="-0.100 0 0.212" rpy="0 0 0"/>
      <geometry><box size="0.136 0.311 0.462"/></geometry>
    </collision>
  </link>
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/>
    <child link="torso_fixed_link"/>
    <origin xyz="-0.086875 0 0.377425" rpy="0 0 0"/>
  </joint>

  <link name="torso_lift_link">
    <collision>
      <origin xyz="-0.07 0 0.315" rpy="0 0 0"/>
      <geometry><box size="0.23 0.34 0.57"/></geometry>
    </collision>
    <!-- the mount that carries the shoulder -->
    <collision>
      <origin xyz="0.105 0.022 0.25" rpy="0 0 0"/>
      <geometry><box size="0.13 0.155 0.20"/></geometry>
    </collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.086875 0 0.37743" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.38615" effort="450" velocity="0.1"/>
  </joint>

  <link name="bellows_link">
    <collision>
      <origin xyz="0.005 0 -0.135" rpy="0 0 0"/>
      <geometry><box size="0.076 0.299 0.327"/></geometry>
    </collision>
  </link>
  <joint name="bellows_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="bellows_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Head with its RGB-D camera. -->
  <link name="head_pan_link">
    <collision>
      <origin xyz="0.036 0 0.055" rpy="0 0 0"/>
      <geometry><box size="0.323 0.286 0.116"/></geometry>
    </collision>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="0.053125 0 0.603001" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" effort="0.32" velocity="1.57"/>
  </joint>

  <link name="head_tilt_link">
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.11 0.21 0.11"/></geometry>
    </collision>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.14253 0 0.057999" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.76" upper="1.45" effort="0.68" velocity="1.57"/>
  </joint>

  <link name="head_camera_link"/>
  <joint name="head_camera_joint" type="fixed">
    <parent link="head_tilt_link"/>
    <child link="head_camera_link"/>
    <origin xyz="0.055 0 0.0225" rpy="0 0 0"/>
  </joint>
  <link name="head_camera_depth_frame"/>
  <joint name="head_camera_depth_joint" type="fixed">
    <parent link="head_camera_link"/>
    <child link="head_camera_depth_frame"/>
    <origin xyz="0 0.045 0" rpy="0 0 0"/>
  </joint>
  <!-- optical frame: z forward, x right, y down -->
  <link name="head_camera_depth_optical_frame"/>
  <joint name="head_camera_depth_optical_joint" type="fixed">
    <parent link="head_camera_depth_frame"/>
    <child link="head_camera_depth_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267949 0 -1.5707963267949"/>
  </joint>

  <!-- The 7-DoF arm. At zero joint values it points along +x. -->
  <link name="shoulder_pan_link">
    <collision>
      <origin xyz="0.063 -0.011 0.036" rpy="0 0 0"/>
      <geometry><box size="0.23 0.127 0.169"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="shoulder_pan_link"/>
    <origin xyz="0.119525 0 0.34858" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6056" upper="1.6056" effort="33.82" velocity="1.256"/>
  </joint>

  <link name="shoulder_lift_link">
    <collision>
      <origin xyz="0.056 0.009 0" rpy="0 0 0"/>
      <geometry><box size="0.232 0.123 0.119"/></geometry>
    </collision>
  </link>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_pan_link"/>
    <child link="shoulder_lift_link"/>
    <origin xyz="0.117 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.221" upper="1.518" effort="131.76" velocity="1.454"/>
  </joint>

  <link name="upperarm_roll_link">
    <collision>
      <origin xyz="0.069 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.055" length="0.2+3"/></geometry>
    </collision>
  </link>
  <joint name="upperarm_roll_joint" type="continuous">
    <parent link="shoulder_lift_link"/>
    <child link="upperarm_roll_link"/>
    <origin xyz="0.219 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="76.94" velocity="1.571"/>
  </joint>

  <link name="elbow_flex_link">
    <collision>
      <origin xyz="0.057 0.009 0" rpy="0 0 0"/>
      <geometry><box size="0.218 0.123 0.104"/></geometry>
    </collision>
  </link>
  <joint name="elbow_flex_joint" type="revolute">
    <parent link="upperarm_roll_link"/>
    <child link="elbow_flex_link"/>
    <origin xyz="0.133 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.251" upper="2.251" effort="66.18" velocity="1.521"/>
  </joint>

  <link name="forearm_roll_link">
    <collision>
      <origin xyz="0.072 -0.018 0" rpy="0 0 0"/>
      <geometry><box size="0.209 0.139 0.104"/></geometry>
    </collision>
  </link>
  <joint name="forearm_roll_joint" type="continuous">
    <parent link="elbow_flex_link"/>
    <child link="forearm_roll_link"/>
    <origin xyz="0.197 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="29.35" velocity="1.571"/>
  </joint>

  <link name="wrist_flex_link">
    <collision>
      <origin xyz="0.032 0.007 0" rpy="0 0 0"/>
      <geometry><box size="0.169 0.121 0.104"/></geometry>
    </collision>
  </link>
  <joint name="wrist_flex_joint" type="revolute">
    <parent link="forearm_roll_link"/>
    <child link="wrist_flex_link"/>
    <origin xyz="0.1245 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.16" upper="2.16" effort="25.7" velocity="2.268"/>
  </joint>

  <link name="wrist_roll_link">
    <collision>
      <origin xyz="-0.002 0 0" rpy="0 1.5707963267949 0"/>
      <geometry><cylinder radius="0.052" length="0.043"/></geometry>
    </collision>
  </link>
  <joint name="wrist_roll_joint" type="continuous">
    <parent link="wrist_flex_link"/>
    <child link="wrist_flex_link"/>
    <origin xyz="0.1385 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit effort="7.36" velocity="2.268"/>
  </joint>

  <!-- Parallel gripper. gripper_link's origin lies between the fingertips; the palm is behind it. -->
  <link name="gripper_link">
    <collision>
      <origin xyz="-0.093 0 0" rpy="0 0 0"/>
      <geometry><box size="0.122 0.126 0.080"/></geometry>
    </collision>
  </link>
  <joint name="gripper_axis" type="fixed">
    <parent link="wrist_roll_link"/>
    <child link="gripper_link"/>
    <origin xyz="0.16645 0 0" rpy="0 0 0"/>
  </joint>

  <!-- Finger pads 0.060 x 0.0143 x 0.0263 m; each pad's inner face lies on its finger link's origin, so the
       gap between the pads is 2 * (0.015425 + finger joint value). -->
  <link name="r_gripper_finger_link">
    <collision>
      <origin xyz="-0.030 0.00715 0" rpy="0 0 0"/>
      <geometry><box size="0.060 0.0143 0.0263"/></geometry>
    </collision>
  </link>
  <joint name="r_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="r_gripper_finger_link"/>
    <origin xyz="0 0.015425 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>

  <link name="l_gripper_finger_link">
    <collision>
      <origin xyz="-0.030 -0.00715 0" rpy="0 0 0"/>
      <geometry><box size="0.060 0.0143 0.0263"/></geometry>
    </collision>
  </link>
  <joint name="l_gripper_finger_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="l_gripper_finger_link"/>
    <origin xyz="0 -0.015425 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0.0" upper="0.05" effort="60" velocity="0.05"/>
  </joint>

</robot>
