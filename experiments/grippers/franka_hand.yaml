# The Franka Hand from its URDF (franka_hand.urdf beside this file) over the shared franka_ros
# hand mesh; paths are relative to this file, with the repository and shared/ side by side.
# Use: placegrasp filter SCENE --gripper experiments/grippers/franka_hand.yaml --out r.json,
# or paste the mapping into a scene file (its paths then relative to the scene).
gripper:
  urdf: franka_hand.urdf
  packages: {franka_ros: ../../../shared/data/meshes/franka_ros}
  tcp: {link: panda_hand, pose: {xyz: [0, 0, 0.1034]}}
  # The centres of the rubber tips' inner faces; the first finger is the +y one.
  fingers:
    - {link: panda_leftfinger, pad: [0, 0, 0.04525]}
    - {link: panda_rightfinger, pad: [0, 0, 0.04525]}
