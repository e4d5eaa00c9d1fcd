# The solvers judged by trials (issue 21; README "The paper's protocol on trials"):
#   make experiment-trials TRIALS_CONFIG=experiments/configs/solver_trials.yaml TRIALS_OUT=notebooks_data/solver_trials
# Each placement method, and the discrete search at other steps, decides every candidate with
# perfect perception; its top 12 are executed in MuJoCo with its witness x_f. success.csv gives
# each row's success and its decision time per candidate (seconds_per_grasp, without trials),
# recall.csv its recall over the achievable candidates: outcome against cost.
experiment: paper_trials
tasks: [mug-hanging, mug-placing, connector-insertion]
meshes: [procedural]
scenarios: 5
seed: 1
prior_breaking: 0   # as its committed results were made, before the prior-breaking layout
grasps: {mug-hanging: 100, mug-placing: 100, connector-insertion: 300}
top_k: 12
methods: [discrete, hybrid, ipopt, nlopt-slsqp, nlopt-mma, ceres]
max_seconds: 0.25
ablation_tasks: []
trials:
  grasp_seeds: 1
  placements: 3
  perception: [perfect]
  in_hand_noise: {tasks: []}
  discrete_step_scales: [0.5, 2, 4]
