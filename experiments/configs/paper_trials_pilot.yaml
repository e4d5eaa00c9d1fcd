# The pilot of the paper's protocol on trials (notebooks_data/paper_trials): the procedural
# scenes, 10 scenarios per task, one grasp seed (30 shards);
#   make experiment-trials TRIALS_CONFIG=experiments/configs/paper_trials_pilot.yaml
# The full protocol is paper_trials.yaml.
experiment: paper_trials
tasks: [mug-hanging, mug-placing, connector-insertion]
meshes: [procedural]
scenarios: 10
seed: 1
prior_breaking: 0   # as its committed results were made, before the prior-breaking layout
grasps: {mug-hanging: 100, mug-placing: 100, connector-insertion: 300}   # candidates per scenario
top_k: 12
methods: [vanilla, sodg, discrete, hybrid]
max_seconds: 0.25
ablation_tasks: [mug-hanging, mug-placing]
ablation_sets: [L, R, LxR, ndf]
trials:
  grasp_seeds: 1
  placements: 3
  perception: [perfect, sensed]
  in_hand_noise: {tasks: [connector-insertion], sigma_translation: [0, 0.0005, 0.001, 0.002]}
