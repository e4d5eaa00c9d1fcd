# The paper's protocol on physics trials (issue 21; README "The paper's protocol on trials"):
#   placegrasp experiment experiments/configs/paper_trials.yaml --out notebooks_data/paper_trials
# Each method's top 12 grasps are executed in MuJoCo with its witness x_f; a candidate is
# achievable when a trial at one of K exact-search placements of the true LxR succeeds. The
# methods see the scene perfectly and through depth cameras and pose estimates (eight cameras:
# the paper's robot had two, which leave ours no grasp on the rack); the physics sees the truth.
# Shards: task × meshes × scenario × grasp seed.
experiment: paper_trials
tasks: [mug-hanging, mug-placing, connector-insertion]
meshes: [procedural, real]
scenarios: 20
seed: 1
prior_breaking: 0.25   # share of procedural hanging scenarios that break the human prior
# Candidates per scenario; the real insertion scenes get 600, because at 300 only 272 of 900
# were clear at any placement and ours had 7-12 to execute (notebooks_data/paper_trials_real);
# at 600 the filter keeps 18, 8 and 35 in those scenarios (README "Candidates and rows").
grasps:
  mug-hanging: 100
  mug-placing: 100
  connector-insertion: {procedural: 300, real: 600}
top_k: 12
methods: [vanilla, sodg, discrete, hybrid]
max_seconds: 0.25
ablation_tasks: [mug-hanging, mug-placing]
ablation_sets: [L, R, LxR, ndf]
oracle: {refinement: 10, motion_step: 0.002, pregrasp_distance: 0.1, friction: 0.5}
trials:
  grasp_seeds: 3
  placements: 3
  perception: [perfect, sensed]
  object_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}   # ArTag-like: 2 mm, 1°
  target_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}
  sensing: {cameras: 8, noise: 1, voxel: 0.002}   # notebooks_data/sensing_views_real
  in_hand_noise: {tasks: [connector-insertion], sigma_translation: [0, 0.0005, 0.001, 0.002]}
  bootstrap: {resamples: 2000, seed: 1}
