# Filter decisions from sensor-built fields against decisions on the true meshes
# (notebooks_data/sensing). Every run filters the same grasps with the task's d_safe, in both
# clearance modes; the environment is filmed alone, its unobserved space taken as occupied.
experiment: sensing
tasks: [mug-hanging, "paper:mug-hanging", "paper:mug-placing", "paper:connector-insertion"]
noise_levels: [0, 1]
voxels: [0.004, 0.008]
# CGAL's surface mesher ran for over 6 minutes on one 8 mm reconstruction of the paper's rack.
poisson_cells: [0.004]
cameras: [2]
methods: [tsdf, poisson-cholmod, poisson-iterative]
modes: [conservative, nominal]
grasps: 100
seed: 0
