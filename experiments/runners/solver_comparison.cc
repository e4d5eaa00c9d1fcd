#include "experiments/runners/solver_comparison.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/grasps/held_grasp.h"
#include "core/placement/discrete_search.h"
#include "core/util/invalid_field.h"

namespace placegrasp {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The conservative (or nominal, as the run says) decision at the method's answer, recomputed
// from θ alone when the set is parametrised (from the witness's x_f for a pose list).
bool RecheckFeasible(const FilterRun& run, const Scene& scene, const Grasp& grasp,
                     const GraspDecision& decision) {
  const PreparedGripper gripper = run.checker->Prepare(grasp.width);
  if (!run.checker->IsClear(gripper, grasp.X_WG)) return false;
  const PlacingSet& set = scene.placing_set;
  if (!set.parametrised()) {
    return run.checker->IsClear(
        gripper, GripperAtPlacement(decision.witness()->X_WOf, scene.object.X_WO0, grasp.X_WG));
  }
  const Eigen::VectorXd& theta = decision.search.theta;
  if (theta.size() != set.dimension() || !theta.allFinite()) return false;
  if ((theta.array() < set.LowerBounds().array()).any() ||
      (theta.array() > set.UpperBounds().array()).any()) {
    return false;
  }
  return run.checker->IsClear(gripper,
                              GripperAtPlacement(set.Pose(theta), scene.object.X_WO0, grasp.X_WG));
}

void CheckRefinement(double refinement) {
  if (!(refinement >= 1) || !std::isfinite(refinement)) {
    throw InvalidField("reference_refinement",
                       "must be at least 1, got " + FormatNumber(refinement));
  }
}

}  // namespace

void CompareRequest::Validate() const {
  if (methods.empty()) throw InvalidField("methods", "names no method");
  settings.Validate();
  for (auto m = methods.begin(); m != methods.end(); ++m) {
    if (std::find(methods.begin(), m, *m) != m) {
      throw InvalidField("methods", "names '" + *m + "' twice; name each method once");
    }
    try {
      method_settings.Validate(*m);
    } catch (const InvalidField& e) {
      if (e.field() != "method") throw;
      throw InvalidField("methods", e.problem());
    }
  }
  method_settings.RequireRead(methods);
  CheckRefinement(reference_refinement);
}

ReferenceSearch RunReferenceSearch(const Scene& scene, const FilterRun& run, double refinement,
                                   bool progress) {
  CheckRefinement(refinement);
  ReferenceSearch reference;
  for (double s : run.steps) reference.steps.push_back(s / refinement);
  std::vector<Placement> placements = scene.placing_set.Sample(reference.steps);
  std::vector<ObjectClearance> object;  // placements the object blocks are skipped here too
  if (run.object) object = run.object->CheckAll(placements);
  const DiscreteSearch search(std::move(placements), false, std::move(object));
  reference.placements = static_cast<long>(search.placements().size());
  ProgressBar bar("reference (grasps)", static_cast<long>(run.grasps.size()), progress);
  const FilterResult filter =
      FilterGrasps(run.grasps, scene.object.X_WO0, *run.checker, search, run.motions.get(), &bar);
  reference.seconds = filter.seconds;
  for (const GraspDecision& d : filter.decisions) {
    reference.feasible.push_back(d.feasible());
    reference.feasible_count += d.feasible();
  }
  return reference;
}

ComparisonResult RunComparison(const Scene& scene, std::vector<Grasp> grasps,
                               const CompareRequest& request) {
  request.Validate();  // before the grid and the reference, which are the expensive parts
  const FilterRun run = PrepareFilter(scene, std::move(grasps), request.settings);
  return CompareMethods(
      scene, run,
      RunReferenceSearch(scene, run, request.reference_refinement, request.settings.progress),
      request);
}

ComparisonResult CompareMethods(const Scene& scene, const FilterRun& run,
                                const ReferenceSearch& reference, const CompareRequest& request) {
  request.Validate();
  ComparisonResult out;
  out.reference = reference;
  out.grasps = static_cast<long>(run.grasps.size());

  ProgressBar bar("compare (methods x grasps)",
                  static_cast<long>(request.methods.size() * run.grasps.size()),
                  request.settings.progress);
  for (const std::string& method : request.methods) {
    MethodSummary summary;
    summary.method = method;
    summary.grasps = static_cast<long>(run.grasps.size());
    const auto search = MakePlacementSearch(method, scene, run, request.method_settings);
    if (!search->available()) {
      summary.available = false;
      summary.note = search->unavailable_reason();
      out.summaries.push_back(summary);
      bar.Advance(summary.grasps);
      continue;
    }
    const FilterResult filter = FilterGrasps(run.grasps, scene.object.X_WO0, *run.checker, *search,
                                             run.motions.get(), &bar);
    summary.total_s = filter.seconds;
    std::vector<double> ms;
    long evaluations = 0;
    for (size_t i = 0; i < run.grasps.size(); ++i) {
      const GraspDecision& d = filter.decisions[i];
      const SearchOutcome& s = d.search;
      const bool feasible = d.feasible();
      const bool reference_feasible = reference.feasible[i];
      summary.feasible += feasible;
      summary.agree_with_reference += feasible == reference_feasible;
      summary.missed += reference_feasible && !feasible;
      summary.extra += feasible && !reference_feasible;
      summary.rejected_by_verification += s.status == SearchStatus::kRejectedByVerification;
      if (feasible && !RecheckFeasible(run, scene, run.grasps[i], d)) ++summary.false_feasible;
      if (d.searched) {
        ++summary.searched;
        ms.push_back(1e3 * s.seconds);
        evaluations += s.sdf_queries;
      }
      GraspComparison row;
      row.grasp_id = run.grasps[i].id;
      row.method = method;
      row.status = d.searched ? ToString(s.status) : ToString(GraspVerdict::kPickCollision);
      row.searched = d.searched;
      row.feasible = feasible;
      row.reference_feasible = reference_feasible;
      row.clearance = s.clearance;
      row.theta = s.theta;
      row.iterations = s.iterations;
      row.sdf_evaluations = s.sdf_queries;
      row.ms = d.searched ? 1e3 * s.seconds : 0;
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
