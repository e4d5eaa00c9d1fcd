#pragma once

#include <string>
#include <vector>

#include "core/filter/filter_run.h"
#include "core/scene/scene.h"
#include "solvers/placement_methods.h"

namespace placegrasp {

/// What `placegrasp compare` (and Python's `compare`) asks for: the methods, their settings,
/// the run's overrides and the reference's refinement. Field names are the front ends' own.
struct CompareRequest {
  std::vector<std::string> methods;
  FilterSettings settings;  ///< settings.progress also draws the comparison's progress bars
  MethodSettings method_settings;
  /// The reference is the discrete search at every step divided by this.
  double reference_refinement = 10;
  /// @throws InvalidField for no or unknown methods, settings out of range or a refinement
  /// below 1.
  void Validate() const;
};

/// One method's row of summary.csv. Counts are over every grasp; times and evaluations are
/// per grasp over those that passed the pick check (the others never reach a search).
struct MethodSummary {
  std::string method;
  bool available = true;
  std::string note;  ///< what to install when not available
  long grasps = 0, searched = 0, feasible = 0;
  long agree_with_reference = 0;
  long false_feasible = 0;  ///< claimed feasible, but the conservative check fails at its θ
  long missed = 0;          ///< the reference found a placement, the method did not
  long extra = 0;           ///< found a placement the reference's samples do not contain
  long rejected_by_verification = 0;
  double median_ms_per_grasp = 0, mean_ms_per_grasp = 0, sdf_evals_per_grasp = 0;
  double total_s = 0;
};

/// One grasp × method row of per_grasp.csv.
struct GraspComparison {
  int grasp_id = 0;
  std::string method, status;
  bool searched = false, feasible = false, reference_feasible = false;
  double clearance = 0, ms = 0;
  Eigen::VectorXd theta;
  int iterations = 0;
  long sdf_evaluations = 0;
};

/// The discrete search at finer steps that every method is compared with.
struct ReferenceSearch {
  std::vector<double> steps;
  long placements = 0, feasible_count = 0;
  std::vector<bool> feasible;  ///< per grasp
  double seconds = 0;
};

struct ComparisonResult {
  long grasps = 0;
  ReferenceSearch reference;
  std::vector<MethodSummary> summaries;
  std::vector<GraspComparison> per_grasp;
};

/// The discrete search over the run's grasps at every one of its steps / refinement.
/// @throws std::invalid_argument for a refinement below 1.
ReferenceSearch RunReferenceSearch(const Scene& scene, const FilterRun& run, double refinement,
                                   bool progress = false);

/// Runs every method on the prepared run's grasps and compares each with `reference`. A method's
/// feasible answers are re-checked here, from its θ alone, by the run's conservative-or-nominal
/// checker (false_feasible).
/// @throws std::invalid_argument when the placing set is a pose list and a continuous method is
/// asked for, or for an invalid request.
ComparisonResult CompareMethods(const Scene& scene, const FilterRun& run,
                                const ReferenceSearch& reference, const CompareRequest& request);
/// The whole comparison: PrepareFilter with request.settings, RunReferenceSearch at
/// request.reference_refinement, then the above.
ComparisonResult RunComparison(const Scene& scene, std::vector<Grasp> grasps,
                               const CompareRequest& request);

/// summary.csv: SummaryCsvHeader() and one SummaryCsvRow per method (no newline at the end of
/// either), as `placegrasp compare` writes it.
std::string SummaryCsvHeader();
std::string SummaryCsvRow(const MethodSummary& summary, const ReferenceSearch& reference);
std::string SummaryCsv(const ComparisonResult& result);
/// per_grasp.csv likewise.
std::string PerGraspCsvHeader();
std::string PerGraspCsvRow(const GraspComparison& row);
std::string PerGraspCsv(const ComparisonResult& result);

}  // namespace placegrasp
