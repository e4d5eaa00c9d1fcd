#include "core/grasps/antipodal_sampler.h"

#include <tbb/parallel_for.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "core/grasps/antipodal_check.h"
#include "core/grasps/grasp_quality.h"
#include "core/sdf/mesh_sdf.h"

namespace placegrasp {

void AntipodalOptions::Validate() const {
  const auto require = [](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument(std::string("antipodal sampler: ") + message);
  };
  require(count > 0, "count must be positive");
  require(friction > 0 && std::isfinite(friction), "friction must be positive");
  require(approach_angles > 0, "approach_angles must be positive");
  require(min_width >= 0 && finger_margin >= 0, "min_width and finger_margin must be ≥ 0");
  require(approach_distance >= 0 && std::isfinite(approach_distance),
          "approach_distance must be ≥ 0");
}

namespace {

constexpr double kRayStartDepth = 0.001;  // metres below the surface where contact rays start

struct Candidate {
  Eigen::Isometry3d X_OG;
  double width, quality;
};

}  // namespace

std::vector<Grasp> SampleAntipodalGrasps(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_WO0,
                                         const GripperGeometry& geometry,
                                         const AntipodalOptions& options) {
  options.Validate();
  const MeshSdf object(mesh_O, "the object mesh");
  const TriangleMesh& mesh = object.mesh();
  const GripperModel gripper(geometry, AntipodalCheckOptions{}.sample_spacing);
  const SupportPlane support = SupportUnder(mesh_O, X_WO0);
  std::vector<double> cumulative_area;
  double total = 0;
  for (int f = 0; f < static_cast<int>(mesh.faces.size()); ++f) {
    cumulative_area.push_back(total += mesh.FaceArea(f));
  }
  const double cos_cone = std::cos(std::atan(options.friction));
  const AntipodalQuality quality_of(mesh, options.friction);
  AntipodalCheckOptions check;
  check.friction = options.friction;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);

  std::vector<Grasp> grasps;
  const int batch = 64, max_batches = std::max(50, options.count);
  for (int b = 0; b < max_batches && static_cast<int>(grasps.size()) < options.count; ++b) {
    // Candidates are drawn sequentially (determinism), checked in parallel.
    std::vector<Candidate> candidates;
    for (int s = 0; s < batch; ++s) {
      const double r = uniform(rng) * total, u = uniform(rng), v = uniform(rng);
      const double phase = uniform(rng);
      const int face =
          static_cast<int>(std::lower_bound(cumulative_area.begin(), cumulative_area.end(), r) -
                           cumulative_area.begin());
      const Eigen::Vector3i& f = mesh.faces[std::min<size_t>(face, mesh.faces.size() - 1)];
      const double su = std::sqrt(u);
      const Eigen::Vector3d p = (1 - su) * mesh.vertices[f[0]] +
                                su * (1 - v) * mesh.vertices[f[1]] + su * v * mesh.vertices[f[2]];
      const Eigen::Vector3d axis = -mesh.FaceNormal(face);
      // Cast from just inside the surface: on scanned meshes a ray that starts on a bumpy face
      // clips its neighbours; from inside, the first hit is where the ray leaves the object.
      const Eigen::Vector3d start = p + kRayStartDepth * axis;
      if (object.Distance(start) >= 0) continue;
      const auto hit = object.FirstHit(start, axis, geometry.max_opening);
      if (!hit || kRayStartDepth + hit->distance < options.min_width) continue;
      const double alignment = hit->normal.dot(axis);  // outward normal at q along the axis
      if (alignment < cos_cone) continue;
      const double contact_width = kRayStartDepth + hit->distance;
      const double width = contact_width + 2 * options.finger_margin;
      if (width > geometry.max_opening) continue;
      // Approach directions perpendicular to the closing axis y = axis.
      const Eigen::Vector3d y = axis;
      const Eigen::Vector3d seed_dir =
          std::abs(y.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
      const Eigen::Vector3d z0 = (seed_dir - seed_dir.dot(y) * y).normalized();
      for (int k = 0; k < options.approach_angles; ++k) {
        const double angle = 2 * M_PI * (k + phase) / options.approach_angles;
        const Eigen::Vector3d z = Eigen::AngleAxisd(angle, y) * z0;
        Eigen::Isometry3d X_OG = Eigen::Isometry3d::Identity();
        X_OG.linear() << y.cross(z), y, z;
        // Grasp depth: the contacts sit at z_G = depth on the pads, between the TCP (0) and
        // 80% of the way to the fingertips, so short handles and shallow rims can be held
        // without the fingertips running into the body.
        const double depth = 0.4 * geometry.finger_length * uniform(rng);
        X_OG.translation() = 0.5 * (p + hit->point) - depth * z;
        candidates.push_back({X_OG, width, quality_of(alignment, p, hit->point)});
      }
    }
    std::vector<char> accepted(candidates.size(), 0);
    tbb::parallel_for(size_t{0}, candidates.size(), [&](size_t i) {
      const Candidate& c = candidates[i];
      accepted[i] = !(options.reject_below_support &&
                      ReachesBelowSupport(gripper, X_WO0 * c.X_OG, c.width, support,
                                          options.approach_distance)) &&
                    CheckAntipodal(object, gripper, c.X_OG, c.width, check).ok;
    });
    for (size_t i = 0; i < candidates.size() && static_cast<int>(grasps.size()) < options.count;
         ++i) {
      if (!accepted[i]) continue;
      Grasp g;
      g.id = static_cast<int>(grasps.size());
      g.X_WG = X_WO0 * candidates[i].X_OG;
      g.width = candidates[i].width;
      g.quality = candidates[i].quality;
      g.source = "antipodal";
      grasps.push_back(g);
    }
  }
  return grasps;
}

}  // namespace placegrasp
