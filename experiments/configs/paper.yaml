# The paper's Tables I-III in simulation (issue 5): `make experiment-paper`, or
#   placegrasp experiment experiments/configs/paper.yaml --out notebooks_data/paper_tables
# and its sweep: placegrasp sweep experiments/configs/paper.yaml --out notebooks_data/sweeps
experiment: paper_tables
tasks: [mug-hanging, mug-placing, connector-insertion]
# procedural scenes, and the real-mesh variants from ../shared/data (skipped when it is absent)
meshes: [procedural, real]
scenarios: 5
seed: 1
prior_breaking: 0   # as its committed results were made, before the prior-breaking layout
grasps: 100
top_k: 12
methods: [vanilla, sodg, discrete, ipopt, nlopt-slsqp, nlopt-mma, nlopt-ccsaq, nlopt-cobyla,
          nlopt-auglag, nlopt-direct, ceres, hybrid]
max_seconds: 0.25
ablation_tasks: [mug-hanging, mug-placing]
ablation_sets: [L, R, LxR, demo]
oracle: {refinement: 10, motion_step: 0.002, pregrasp_distance: 0.1, friction: 0.5}
noise: {sigma_translation: 0.002, sigma_rotation: 0.02, draws: 20}
sweep:
  d_safe: [0, 0.002, 0.005, 0.01, 0.015, 0.02]
  step_scales: [0.5, 1, 2]
  methods: [discrete, hybrid]
  meshes: [procedural]
