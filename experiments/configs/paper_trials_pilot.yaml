experiment: paper_trials
tasks: [mug-hanging, mug-placing, connector-insertion]
meshes: [procedural]
scenarios: 4
seed: 1
grasps: 100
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
