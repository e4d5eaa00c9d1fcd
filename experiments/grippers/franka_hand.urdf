<?xml version="1.0"?>
<!-- The Franka Hand (Panda gripper), written for placegrasp from the dimensions franka_ros
     publishes in franka_description/robots/common/franka_hand.xacro: the hand body is its
     collision mesh hand.stl (shared/data/meshes/franka_ros/hand_collision.stl, package
     franka_ros), each finger the four collision boxes of that file (screw mount, carriage
     sledge, diagonal finger, rubber tip), on prismatic joints 0.0584 m above the hand frame,
     0 to 0.04 m each. The TCP is the published hand_tcp, 0.1034 m along the hand's z.
     Scene use: gripper: {urdf: franka_hand.urdf, packages: {franka_ros: DIR},
       tcp: {link: panda_hand, pose: {xyz: [0, 0, 0.1034]}},
       fingers: [{link: panda_leftfinger, pad: [0, 0, 0.04525]},
                 {link: panda_rightfinger, pad: [0, 0, 0.04525]}]}
     (the pads are the centres of the rubber tips' inner faces). -->
<robot name="franka_hand">
  <link name="panda_hand">
    <collision>
      <geometry>
        <mesh filename="package://franka_ros/hand_collision.stl"/>
      </geometry>
    </collision>
  </link>
  <link name="panda_leftfinger">
    <collision>
      <origin xyz="0 0.0185 0.011" rpy="0 0 0"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0068 0.0022" rpy="0 0 0"/>
      <geometry><box size="0.022 0.0088 0.0038"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.0159 0.02835" rpy="0.5235987756 0 0"/>
      <geometry><box size="0.0175 0.007 0.0235"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 0.00758 0.04525" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
    </collision>
  </link>
  <link name="panda_rightfinger">
    <collision>
      <origin xyz="0 -0.0185 0.011" rpy="0 0 0"/>
      <geometry><box size="0.022 0.015 0.02"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0068 0.0022" rpy="0 0 0"/>
      <geometry><box size="0.022 0.0088 0.0038"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.0159 0.02835" rpy="-0.5235987756 0 0"/>
      <geometry><box size="0.0175 0.007 0.0235"/></geometry>
    </collision>
    <collision>
      <origin xyz="0 -0.00758 0.04525" rpy="0 0 0"/>
      <geometry><box size="0.0175 0.0152 0.0185"/></geometry>
    </collision>
  </link>
  <joint name="panda_finger_joint1" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_leftfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="100" lower="0.0" upper="0.04" velocity="0.2"/>
  </joint>
  <joint name="panda_finger_joint2" type="prismatic">
    <parent link="panda_hand"/>
    <child link="panda_rightfinger"/>
    <origin xyz="0 0 0.0584" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit effort="100" lower="0.0" upper="0.04" velocity="0.2"/>
    <mimic joint="panda_finger_joint1"/>
  </joint>
</robot>
