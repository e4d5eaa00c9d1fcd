# Where sensed hanging fails, part 2 of 2 (notebooks_data/sensed_hanging_causes/README.md): the
# real rack's sensed field of paper_trials.yaml with exact estimates of x0 and the peg, so that
# only the field differs from the truth. Part 1 is paper_trials_real_hanging_poses.yaml.
#   placegrasp experiment experiments/configs/paper_trials_real_hanging_field.yaml --out notebooks_data/sensed_hanging_causes/field
experiment: paper_trials
tasks: [mug-hanging]
meshes: [real]
scenarios: 3
seed: 1
prior_breaking: 0
grasps: {mug-hanging: 100}
top_k: 12
methods: [discrete]
max_seconds: 0.25
ablation_tasks: []
trials:
  grasp_seeds: 1
  placements: 3
  perception: [sensed]
  object_error: {sigma_translation: 0, sigma_rotation: 0}
  target_error: {sigma_translation: 0, sigma_rotation: 0}
  sensing: {cameras: 8, noise: 1, voxel: 0.002}
  in_hand_noise: {tasks: []}
