# The YCB mug (025_mug) hung on the NDF mug rack (simple_rack.obj), with real meshes from
# shared/data/meshes (see its SOURCES.md for origins and licences). Paths are relative to this
# file: the repository and shared/ sit side by side.
#
# The rack is scaled by 0.75 (peg radius 7.1 mm) so the mug's 21 mm handle hole can take the
# peg. Its peg rises 50 degrees from the post along +x. The nominal placing pose puts the peg
# 1 mm below the upper inner edge of the handle (mug frame: handle on +x, hole along y at
# y = 0.0173, z = 0.042), the mug's y axis along the peg and its x axis up, so the body hangs
# below the peg with its opening facing +y. The placing set slides the mug along the peg and
# swings it about the peg's axis.
object:
  mesh: ../../../shared/data/meshes/ycb/025_mug/nontextured.ply
  kind: mug
  pose: {xyz: [0.0, -0.1, 0.0006], rpy: [0.0, 0.0, -0.523598775598]}
environment:
  - name: table
    box: {size: [0.9, 0.8, 0.04]}
    pose: {xyz: [0.05, 0.0, -0.02]}
  - name: rack
    mesh: ../../../shared/data/meshes/ndf_robot/simple_rack.obj
    scale: 0.75
    pose: {xyz: [0.25, 0.15, 0.004762]}
placing_set:
  nominal: {matrix: [[-0.772810070817, 0.634637372397, 0.000000000000, 0.339919268051], [0.000000000000, 0.000000000000, 1.000000000000, 0.108000000000], [0.634637372397, 0.772810070817, -0.000000000000, 0.155207088531], [0.000000000000, 0.000000000000, 0.000000000000, 1.000000000000]]}
  factors:
    - linear: {axis: [0.634637372397231, 0.0, 0.772810070817363], range: [-0.02, 0.02], step: 0.005}
    - rotation: {axis: [0.634637372397231, 0.0, 0.772810070817363], point: [0.268375, 0.150000, 0.119888], range: [-0.4, 0.4], step: 0.1}
gripper: {preset: franka_panda}
d_safe: 0.005
grasps: {detector: multiview, count: 200, seed: 1}
sdf: {voxel: 0.002, padding: 0.03}
# What a physics trial judges (placegrasp trial): the mug borne by the rack alone; the last leg
# slides it down the peg from 12 cm beyond the placement.
task: {type: hanging, support: rack}
motion: {place_direction: [-0.634637372397231, 0.0, -0.772810070817363], place_leg: 0.12}
