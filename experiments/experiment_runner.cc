#include "experiments/experiment_runner.h"

#include "experiments/paper_experiment.h"
#include "experiments/sensing_experiment.h"
#include "experiments/solver_experiment.h"

namespace placegrasp {

std::vector<std::string> RunExperiment(const std::string& config, const std::string& out_dir,
                                       const std::string& commit, bool progress) {
  const std::string kind = ExperimentKind(config);
  if (kind == "paper_tables") {
    RunPaperExperiment(LoadPaperExperimentConfig(config), out_dir, commit, progress);
    return {"success.csv", "recall.csv", "ablation.csv", "per_grasp.csv", "manifest.json"};
  }
  if (kind == "sensing") {
    RunSensingExperiment(LoadSensingExperimentConfig(config), out_dir, commit, progress);
    return {"sensing.csv", "manifest.json"};
  }
  RunSolverExperiment(LoadSolverExperimentConfig(config), out_dir, commit, progress);
  return {"summary.csv", "per_grasp.csv", "manifest.json"};
}

}  // namespace placegrasp
