# Filter decisions from sensor-built fields against decisions on the true meshes
# (notebooks_data/sensing). Every run filters the same grasps, conservatively, with the task's
# d_safe; the environment is filmed alone by the cameras, the unobserved space taken as occupied.
experiment: sensing
tasks: [mug-hanging, "paper:mug-hanging", "paper:mug-placing", "paper:connector-insertion"]
noise_levels: [0, 0.5, 1]
voxels: [0.004, 0.008]
cameras: [2]
methods: [tsdf, poisson-cholmod, poisson-iterative]
grasps: 100
seed: 0
