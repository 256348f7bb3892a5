<?xml version="1.0"?>
<!-- autoscan's own Clearpath Husky: Clearpath's published figures (base 0.9874 x 0.5709 x 0.2475 m,
     wheelbase 0.512 m, track 0.5708 m, wheel radius 0.1651 m, width 0.1143 m, wheel mass 2.637 kg,
     base inertial from husky_description, total 46.034 kg) with the project's own simple meshes
     (made by `autoscan mesh husky`) and a LiDAR on a mast. base_link sits 0.13228 m above flat
     ground (wheel radius minus the 0.03282 m wheel offset). -->
<robot name="husky">
  <material name="husky_yellow"><color rgba="0.95 0.76 0.05 1.0"/></material>
  <material name="dark_grey"><color rgba="0.2 0.2 0.2 1.0"/></material>
  <material name="black"><color rgba="0.05 0.05 0.05 1.0"/></material>

  <link name="base_link">
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><mesh filename="meshes/chassis.obj"/></geometry>
      <material name="husky_yellow"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.12375" rpy="0 0 0"/>
      <geometry><box size="0.9874 0.5709 0.2475"/></geometry>
    </collision>
    <inertial>
      <mass value="33.455"/>
      <origin xyz="-0.08748 -0.00085 0.09947"/>
      <inertia ixx="0.6022" ixy="-0.02364" ixz="-0.1197" iyy="1.7386" iyz="-0.001544" izz="2.0296"/>
    </inertial>
  </link>

  <link name="front_left_wheel_link">
    <visual>
      <geometry><mesh filename="meshes/wheel.obj"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder length="0.1143" radius="0.1651"/></geometry>
    </collision>
    <inertial>
      <mass value="2.637"/>
      <origin xyz="0 0 0"/>
      <inertia ixx="0.02467" ixy="0" ixz="0" iyy="0.04411" iyz="0" izz="0.02467"/>
    </inertial>
  </link>
  <joint name="front_left_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="front_left_wheel_link"/>
    <origin xyz="0.256 0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="front_right_wheel_link">
    <visual>
      <geometry><mesh filename="meshes/wheel.obj"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder length="0.1143" radius="0.1651"/></geometry>
    </collision>
    <inertial>
      <mass value="2.637"/>
      <origin xyz="0 0 0"/>
      <inertia ixx="0.02467" ixy="0" ixz="0" iyy="0.04411" iyz="0" izz="0.02467"/>
    </inertial>
  </link>
  <joint name="front_right_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="front_right_wheel_link"/>
    <origin xyz="0.256 -0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="rear_left_wheel_link">
    <visual>
      <geometry><mesh filename="meshes/wheel.obj"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder length="0.1143" radius="0.1651"/></geometry>
    </collision>
    <inertial>
      <mass value="2.637"/>
      <origin xyz="0 0 0"/>
      <inertia ixx="0.02467" ixy="0" ixz="0" iyy="0.04411" iyz="0" izz="0.02467"/>
    </inertial>
  </link>
  <joint name="rear_left_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="rear_left_wheel_link"/>
    <origin xyz="-0.256 0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <link name="rear_right_wheel_link">
    <visual>
      <geometry><mesh filename="meshes/wheel.obj"/></geometry>
      <material name="black"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
      <geometry><cylinder length="0.1143" radius="0.1651"/></geometry>
    </collision>
    <inertial>
      <mass value="2.637"/>
      <origin xyz="0 0 0"/>
      <inertia ixx="0.02467" ixy="0" ixz="0" iyy="0.04411" iyz="0" izz="0.02467"/>
    </inertial>
  </link>
  <joint name="rear_right_wheel" type="continuous">
    <parent link="base_link"/>
    <child link="rear_right_wheel_link"/>
    <origin xyz="-0.256 -0.2854 0.03282" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
  </joint>

  <!-- Mast and LiDAR: 0.511 kg and 1.52 kg (Hesai Pandar40P: 116 mm across, 76.4 mm tall). -->
  <link name="lidar_mast_link">
    <visual>
      <geometry><mesh filename="meshes/mast.obj"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.175" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.35"/></geometry>
    </collision>
    <inertial>
      <mass value="0.511"/>
      <origin xyz="0 0 0.175"/>
      <inertia ixx="0.005323" ixy="0" ixz="0" iyy="0.005323" iyz="0" izz="0.000213"/>
    </inertial>
  </link>
  <joint name="lidar_mast_joint" type="fixed">
    <parent link="base_link"/>
    <child link="lidar_mast_link"/>
    <origin xyz="0.1 0 0.2475" rpy="0 0 0"/>
  </joint>

  <link name="lidar_link">
    <visual>
      <geometry><mesh filename="meshes/lidar.obj"/></geometry>
      <material name="dark_grey"/>
    </visual>
    <collision>
      <geometry><cylinder length="0.0764" radius="0.058"/></geometry>
    </collision>
    <inertial>
      <mass value="1.52"/>
      <origin xyz="0 0 0"/>
      <inertia ixx="0.002018" ixy="0" ixz="0" iyy="0.002018" iyz="0" izz="0.002557"/>
    </inertial>
  </link>
  <joint name="lidar_joint" type="fixed">
    <parent link="lidar_mast_link"/>
    <child link="lidar_link"/>
    <origin xyz="0 0 0.3882" rpy="0 0 0"/>
  </joint>
</robot>
