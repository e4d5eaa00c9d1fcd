# The real-mesh pilot of the paper's protocol on trials (notebooks_data/paper_trials_real): the
# shared meshes (README "Scenarios": the YCB mug on the NDF rack, a GSO mug on the NDF shelf, the
# Factory peg and hole), 3 scenarios per task, one grasp seed, no ablation and no in-hand sweep
# (9 shards; a real-mesh trial costs about ten procedural ones); sensed through eight cameras at
# 2 mm (notebooks_data/sensing_views_real: two or four leave ours no grasp on the rack);
#   make experiment-trials TRIALS_CONFIG=experiments/configs/paper_trials_pilot_real.yaml TRIALS_OUT=notebooks_data/paper_trials_real
# The full protocol, with both, is paper_trials.yaml.
experiment: paper_trials
tasks: [mug-hanging, mug-placing, connector-insertion]
meshes: [real]
scenarios: 3
seed: 1
prior_breaking: 0   # as its committed results were made, before the prior-breaking layout
grasps: {mug-hanging: 100, mug-placing: 100, connector-insertion: 300}   # candidates per scenario
top_k: 12
methods: [vanilla, sodg, discrete, hybrid]
max_seconds: 0.25
ablation_tasks: []
trials:
  grasp_seeds: 1
  placements: 3
  perception: [perfect, sensed]
  sensing: {cameras: 8, noise: 1, voxel: 0.002}   # the paper's two views leave ours no grasp on the rack
  in_hand_noise: {tasks: []}
