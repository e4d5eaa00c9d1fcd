# Where ours' witness sits on the real rack (notebooks_data/witness_order/README.md): the discrete
# search in the paper's grid order, whose first clear placement is often the placing set's corner,
# beside the same search trying the set's nominal first (placement_order.h). Scenarios, grasps,
# pose estimates and cameras are drawn as in paper_trials.yaml's real hanging shards of grasp
# seed 0, so its `discrete` rows repeat that run's. No truth trials: success only.
#   placegrasp experiment experiments/configs/paper_trials_real_hanging_order.yaml --out notebooks_data/witness_order
experiment: paper_trials
tasks: [mug-hanging]
meshes: [real]
scenarios: 20
seed: 1
prior_breaking: 0.25
grasps: {mug-hanging: 100}
top_k: 12
methods: [discrete]
max_seconds: 0.25
ablation_tasks: []
oracle: {refinement: 10, motion_step: 0.002, pregrasp_distance: 0.1, friction: 0.5}
trials:
  grasp_seeds: 1
  placements: 0
  perception: [perfect, sensed]
  object_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}
  target_error: {sigma_translation: 0.002, sigma_rotation: 0.0175}
  sensing: {cameras: 8, noise: 1, voxel: 0.002}
  in_hand_noise: {tasks: []}
  discrete_placement_orders: [nominal-outward]
