# How many environment cameras and what voxel the TSDF needs (notebooks_data/sensing_views):
#   placegrasp experiment experiments/configs/sensing_views.yaml --out notebooks_data/sensing_views
# The paper's tasks filmed by 2 (the paper's cell), 4 and 8 cameras around the workspace, fused
# at 2 and 4 mm, in conservative mode: its misses against the true meshes, and its 0 false
# feasible.
experiment: sensing
tasks: ["paper:mug-hanging", "paper:mug-placing", "paper:connector-insertion"]
noise_levels: [1]
voxels: [0.002, 0.004]
cameras: [2, 4, 8]
methods: [tsdf]
modes: [conservative]
grasps: 100
seed: 0
