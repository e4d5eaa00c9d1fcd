# Every placement method on the default task and on the real-mesh mug-on-rack config, at several
# discrete steps (multiples of each scene's own steps) and solver tolerances, against the
# discrete search at 10x finer steps. Run with `make experiment-solvers`; the results and their
# reading are in notebooks_data/solver_comparison/.
experiment: solver_comparison
scenes:
  - task: mug-hanging
  - file: ycb_mug_ndf_rack.yaml
methods: [discrete, ipopt, nlopt-slsqp, nlopt-mma, nlopt-ccsaq, nlopt-cobyla, nlopt-auglag,
          nlopt-direct, ceres, hybrid]
discrete_step_scales: [8, 4, 2, 1]
tolerances: [1.0e-3, 1.0e-6]
reference_refinement: 10
max_seconds: 1.0
max_iterations: 200
