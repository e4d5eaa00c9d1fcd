# Where sensed hanging fails, part 1 of 2 (notebooks_data/sensed_hanging_causes/README.md): the
# real rack sensed as in paper_trials.yaml (eight cameras, 2 mm / 1° estimates of x0 and the peg),
# beside the true environment with x0 off by 2 mm (the in-hand row). Part 2 is
# paper_trials_real_hanging_field.yaml.
#   placegrasp experiment experiments/configs/paper_trials_real_hanging_poses.yaml --out notebooks_data/sensed_hanging_causes/poses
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
  object_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}
  target_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}
  sensing: {cameras: 8, noise: 1, voxel: 0.002}
  in_hand_noise: {tasks: [mug-hanging], sigma_translation: [0.002]}
