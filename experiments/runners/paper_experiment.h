#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "experiments/runners/paper_config.h"

namespace placegrasp {

/// Whether `method` calls the grasp feasible by the rule-based stand-in for SODG (the paper's
/// semantic rules): hanging needs a grasp off the handle, placing one off the body, insertion a
/// top-down one.
bool SodgFeasible(const std::string& task, const std::string& part);

/// Tables I–III of the paper, measured: per task × scenario, the ground truth of every
/// candidate (ClearanceOracle), every method's feasibility and executed top-k, and the
/// ablation over placing sets. Writes, all together or not at all: success.csv (Table I: task
/// success and success under execution noise), recall.csv (Table II: recall over Vanilla's
/// executed grasps and over every candidate), ablation.csv (Table III), per_grasp.csv (truth
/// and every method's decision) and manifest.json (commit, seeds, options, scenarios, times).
void RunPaperExperiment(const PaperExperimentConfig& config, const std::string& out_dir,
                        const std::string& commit, bool progress);

/// The sweep: every sweep method at every d_safe × step scale, on the same scenarios and truth.
/// Writes out_dir/sweep.csv and out_dir/manifest.json.
void RunSweep(const PaperExperimentConfig& config, const std::string& out_dir,
              const std::string& commit, bool progress);

}  // namespace placegrasp
