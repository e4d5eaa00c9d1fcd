# How many cameras the TSDF needs on the shared meshes (notebooks_data/sensing_views_real):
#   placegrasp experiment experiments/configs/sensing_views_real.yaml --out notebooks_data/sensing_views_real
# sensing_views.yaml on the real-mesh scenarios (scenario 0 of each task: the YCB mug on the NDF
# rack, the GSO mug on the NDF shelf, the Factory peg and hole; README "Scenarios"): 2 (the
# paper's cell), 4 and 8 cameras, fused at 2 and 4 mm, conservative mode, against the true meshes.
experiment: sensing
tasks: ["real:mug-hanging", "real:mug-placing", "real:connector-insertion"]
noise_levels: [1]
voxels: [0.002, 0.004]
cameras: [2, 4, 8]
methods: [tsdf]
modes: [conservative]
grasps: 300
seed: 0
