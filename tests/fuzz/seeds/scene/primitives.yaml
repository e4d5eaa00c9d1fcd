object:
  procedural: {type: mug, radius: 0.04, height: 0.09}
  pose: {xyz: [0, 0, 0], quat_wxyz: [1, 0, 0, 0]}
environment:
  - {name: table, box: {size: [0.8, 0.8, 0.04]}, pose: {xyz: [0, 0, -0.02], rpy: [0, 0, 0]}}
  - {sphere: {radius: 0.05}, pose: {xyz: [0.3, 0, 0.05], rpy: [0, 0, 0]}}
  - {capsule: {radius: 0.01, length: 0.2}, pose: {xyz: [0.2, 0.2, 0.1], rpy: [1.57, 0, 0]}}
placing_set:
  poses:
    - {xyz: [0.3, 0.0, 0.2], rpy: [0, 0, 0]}
    - {xyz: [0.3, 0.1, 0.2], rpy: [0, 0, 1.0]}
gripper: {preset: generic, max_opening: 0.08}
d_safe: 0.004
grasps: {detector: antipodal, count: 10, seed: 1}
sdf: {voxel: 0.004, padding: 0.03}
