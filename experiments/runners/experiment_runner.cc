#include "experiments/runners/experiment_runner.h"

#include "core/io/yaml_reader.h"
#include "core/util/enum_names.h"
#include "experiments/runners/paper_experiment.h"
#include "experiments/runners/sensing_experiment.h"
#include "experiments/runners/solver_experiment.h"

namespace placegrasp {
namespace {

enum class ExperimentKind { kPaperTables, kSolverComparison, kSensing };
constexpr EnumName<ExperimentKind> kExperimentKindNames[] = {
    {ExperimentKind::kPaperTables, "paper_tables"},
    {ExperimentKind::kSolverComparison, "solver_comparison"},
    {ExperimentKind::kSensing, "sensing"}};

ExperimentKind ReadKind(const std::string& path) {
  const YamlReader in(path, "experiment");
  if (!in.root().IsMap()) in.Fail(in.root(), "(top level)", "expected a mapping of keys");
  const YAML::Node node = in.Required(in.root(), "experiment", "");
  try {
    return ValueOf(kExperimentKindNames, in.String(node, "experiment"), "experiment");
  } catch (const std::invalid_argument& e) {
    in.Fail(node, "experiment", e.what());
  }
}

}  // namespace

std::vector<std::string> RunExperiment(const std::string& config, const std::string& out_dir,
                                       const std::string& commit, bool progress) {
  switch (ReadKind(config)) {
    case ExperimentKind::kPaperTables:
      RunPaperExperiment(LoadPaperExperimentConfig(config), out_dir, commit, progress);
      return {"success.csv", "recall.csv", "ablation.csv", "per_grasp.csv", "manifest.json"};
    case ExperimentKind::kSensing:
      RunSensingExperiment(LoadSensingExperimentConfig(config), out_dir, commit, progress);
      return {"sensing.csv", "manifest.json"};
    case ExperimentKind::kSolverComparison:
      break;
  }
  RunSolverExperiment(LoadSolverExperimentConfig(config), out_dir, commit, progress);
  return {"summary.csv", "per_grasp.csv", "manifest.json"};
}

}  // namespace placegrasp
