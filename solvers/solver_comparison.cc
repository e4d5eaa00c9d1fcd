#include "solvers/solver_comparison.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "solvers/solver_registry.h"

namespace placegrasp {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The conservative (or nominal, as the run says) decision at g_f(θ), recomputed from θ alone.
bool RecheckFeasible(const TaskFilterRun& run, const Scene& scene, const Grasp& grasp,
                     const Eigen::VectorXd& theta) {
  const PreparedGripper gripper = run.checker->Prepare(grasp.width);
  if (!run.checker->IsClear(gripper, grasp.X_WG)) return false;
  const PlacingSet& set = scene.placing_set;
  if (theta.size() != set.dimension() || !theta.allFinite()) return false;
  if ((theta.array() < set.LowerBounds().array()).any() ||
      (theta.array() > set.UpperBounds().array()).any()) {
    return false;
  }
  const Eigen::Isometry3d X_WGf = set.Pose(theta) * scene.object.X_WO0.inverse() * grasp.X_WG;
  return run.checker->IsClear(gripper, X_WGf);
}

void CheckRefinement(double refinement) {
  if (!(refinement >= 1) || !std::isfinite(refinement)) {
    throw std::invalid_argument("the reference refinement must be at least 1, got " +
                                std::to_string(refinement));
  }
}

}  // namespace

void ComparisonOptions::Validate() const {
  if (methods.empty()) throw std::invalid_argument("--methods names no method");
  for (const std::string& m : methods) (void)MakePlacementSolver(m);  // names unknown ones
  CheckRefinement(reference_refinement);
  solver.Validate();
}

ReferenceSearch RunReferenceSearch(const Scene& scene, const TaskFilterRun& run, double refinement,
                                   bool progress) {
  CheckRefinement(refinement);
  ReferenceSearch reference;
  for (double s : run.steps) reference.steps.push_back(s / refinement);
  const std::vector<Placement> placements = scene.placing_set.Sample(reference.steps);
  reference.placements = static_cast<long>(placements.size());
  ProgressBar bar("reference (grasps)", static_cast<long>(run.grasps.size()), progress);
  DiscreteFilterOptions options;
  options.progress = &bar;
  const DiscreteFilterResult filter =
      RunDiscreteFilter(run.grasps, placements, scene.object.X_WO0, *run.checker, options);
  reference.seconds = filter.seconds;
  for (const GraspDecision& d : filter.decisions) {
    reference.feasible.push_back(d.feasible());
    reference.feasible_count += d.feasible();
  }
  return reference;
}

ComparisonResult CompareMethods(const Scene& scene, const TaskFilterRun& run,
                                const ComparisonOptions& options) {
  options.Validate();  // before the reference search, which is the expensive part
  return CompareMethods(
      scene, run, RunReferenceSearch(scene, run, options.reference_refinement, options.progress),
      options);
}

ComparisonResult CompareMethods(const Scene& scene, const TaskFilterRun& run,
                                const ReferenceSearch& reference,
                                const ComparisonOptions& options) {
  options.Validate();
  ComparisonResult out;
  out.reference = reference;

  const auto field = SolverFieldFor(run, options.field);
  ProgressBar bar("compare (methods x grasps)",
                  static_cast<long>(options.methods.size() * run.grasps.size()), options.progress);
  for (const std::string& method : options.methods) {
    MethodSummary summary;
    summary.method = method;
    summary.grasps = static_cast<long>(run.grasps.size());
    const auto solver =
        MakePlacementSolver(method, OptionsForRun(method, options.solver, run.steps));
    if (!solver->available()) {
      summary.available = false;
      summary.note = solver->unavailable_reason();
      out.summaries.push_back(summary);
      bar.Advance(summary.grasps);
      continue;
    }
    std::vector<SolvedGrasp> solved;
    const DiscreteFilterResult filter =
        RunSolverFilter(run.grasps, scene.placing_set, scene.object.X_WO0, *run.checker, field,
                        *solver, options.problem, &solved, &bar);
    summary.total_s = filter.seconds;
    std::vector<double> ms;
    long evaluations = 0;
    for (size_t i = 0; i < run.grasps.size(); ++i) {
      const SolvedGrasp& s = solved[i];
      const bool feasible = s.decision.feasible();
      const bool reference_feasible = reference.feasible[i];
      summary.feasible += feasible;
      summary.agree_with_reference += feasible == reference_feasible;
      summary.missed += reference_feasible && !feasible;
      summary.extra += feasible && !reference_feasible;
      summary.rejected_by_verification += s.result.status == SolverStatus::kRejectedByVerification;
      if (feasible && !RecheckFeasible(run, scene, run.grasps[i], s.result.theta)) {
        ++summary.false_feasible;
      }
      if (s.searched) {
        ++summary.searched;
        ms.push_back(1e3 * s.result.seconds);
        evaluations += s.result.sdf_evaluations;
      }
      GraspComparison row;
      row.grasp_id = run.grasps[i].id;
      row.method = method;
      row.status = s.searched ? ToString(s.result.status) : "pick_collision";
      row.searched = s.searched;
      row.feasible = feasible;
      row.reference_feasible = reference_feasible;
      row.clearance = s.result.clearance;
      row.theta = s.result.theta;
      row.iterations = s.result.iterations;
      row.sdf_evaluations = s.result.sdf_evaluations;
      row.ms = s.searched ? 1e3 * s.result.seconds : 0;
      out.per_grasp.push_back(row);
    }
    summary.median_ms_per_grasp = Median(ms);
    if (!ms.empty()) {
      double sum = 0;
      for (double m : ms) sum += m;
      summary.mean_ms_per_grasp = sum / ms.size();
      summary.sdf_evals_per_grasp = static_cast<double>(evaluations) / ms.size();
    }
    out.summaries.push_back(summary);
  }
  return out;
}

std::string SummaryCsvHeader() {
  return "method,available,grasps,searched,feasible,agree_with_reference,false_feasible,missed,"
         "extra,rejected_by_verification,median_ms_per_grasp,mean_ms_per_grasp,"
         "sdf_evals_per_grasp,total_s,reference_feasible,reference_placements";
}

std::string SummaryCsvRow(const MethodSummary& m, const ReferenceSearch& reference) {
  std::ostringstream s;
  s << m.method << "," << (m.available ? 1 : 0) << "," << m.grasps << "," << m.searched << ","
    << m.feasible << "," << m.agree_with_reference << "," << m.false_feasible << "," << m.missed
    << "," << m.extra << "," << m.rejected_by_verification << "," << m.median_ms_per_grasp << ","
    << m.mean_ms_per_grasp << "," << m.sdf_evals_per_grasp << "," << m.total_s << ","
    << reference.feasible_count << "," << reference.placements;
  return s.str();
}

std::string SummaryCsv(const ComparisonResult& result) {
  std::string csv = SummaryCsvHeader() + "\n";
  for (const MethodSummary& m : result.summaries) {
    csv += SummaryCsvRow(m, result.reference) + "\n";
  }
  return csv;
}

std::string PerGraspCsvHeader() {
  return "grasp_id,method,status,feasible,reference_feasible,clearance,theta,iterations,"
         "sdf_evaluations,ms";
}

std::string PerGraspCsvRow(const GraspComparison& r) {
  std::ostringstream s, theta;
  s.precision(10);
  theta.precision(12);
  for (int i = 0; i < r.theta.size(); ++i) theta << (i ? ";" : "") << r.theta[i];
  s << r.grasp_id << "," << r.method << "," << r.status << "," << (r.feasible ? 1 : 0) << ","
    << (r.reference_feasible ? 1 : 0) << ",";
  if (std::isfinite(r.clearance) && r.searched) s << r.clearance;
  s << "," << theta.str() << "," << r.iterations << "," << r.sdf_evaluations << "," << r.ms;
  return s.str();
}

std::string PerGraspCsv(const ComparisonResult& result) {
  std::string csv = PerGraspCsvHeader() + "\n";
  for (const GraspComparison& r : result.per_grasp) csv += PerGraspCsvRow(r) + "\n";
  return csv;
}

}  // namespace placegrasp
