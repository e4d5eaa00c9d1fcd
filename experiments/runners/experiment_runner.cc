#include "experiments/runners/experiment_runner.h"

#include <stdexcept>

#include "core/io/yaml_reader.h"
#include "core/util/enum_names.h"
#include "experiments/runners/paper_experiment.h"
#include "experiments/runners/paper_trials.h"
#include "experiments/runners/sensing_experiment.h"
#include "experiments/runners/solver_experiment.h"
#include "experiments/shards/shard_runner.h"

namespace placegrasp {
namespace {

enum class ExperimentKind { kPaperTables, kPaperTrials, kSolverComparison, kSensing };
constexpr EnumName<ExperimentKind> kExperimentKindNames[] = {
    {ExperimentKind::kPaperTables, "paper_tables"},
    {ExperimentKind::kPaperTrials, "paper_trials"},
    {ExperimentKind::kSolverComparison, "solver_comparison"},
    {ExperimentKind::kSensing, "sensing"}};

ExperimentKind ReadKind(const std::string& path) {
  const YamlReader in(path, "experiment");
  if (!in.root().IsMap()) in.Fail(in.root(), "(top level)", "expected a mapping of keys");
  if (!in.root()["experiment"] && in.root()["object"] && in.root()["placing_set"]) {
    in.Fail(in.root(), "experiment",
            "missing; this is a scene file, not an experiment config; run it with `placegrasp "
            "filter " + path + " --out FILE`");
  }
  const YAML::Node node = in.Required(in.root(), "experiment", "");
  try {
    return ValueOf(kExperimentKindNames, in.String(node, "experiment"), "experiment");
  } catch (const std::invalid_argument& e) {
    in.Fail(node, "experiment", e.what());
  }
}

}  // namespace

std::unique_ptr<ShardedExperiment> LoadExperiment(const std::string& config, bool sweep) {
  switch (ReadKind(config)) {
    case ExperimentKind::kPaperTables: {
      const PaperExperimentConfig paper = LoadPaperExperimentConfig(config);
      return sweep ? SweepExperiment(paper) : PaperExperiment(paper);
    }
    case ExperimentKind::kPaperTrials:
      if (!sweep) return PaperTrialsExperiment(LoadPaperExperimentConfig(config));
      break;
    case ExperimentKind::kSensing:
      if (!sweep) return SensingExperiment(LoadSensingExperimentConfig(config));
      break;
    case ExperimentKind::kSolverComparison:
      if (!sweep) return SolverExperiment(LoadSolverExperimentConfig(config));
      break;
  }
  throw std::invalid_argument(config + ": a sweep needs an `experiment: paper_tables` config");
}

std::vector<std::string> RunExperiment(const std::string& config, const std::string& out_dir,
                                       const std::string& commit, bool progress) {
  ShardRunOptions options;
  options.out_dir = out_dir;
  options.commit = commit;
  options.progress = progress;
  return RunAllShards(*LoadExperiment(config), options);
}

}  // namespace placegrasp
