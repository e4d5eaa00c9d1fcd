#include "core/sensing/sensed_geometry.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "core/sdf/occupancy_sdf.h"
#include "core/util/progress_bar.h"
#include "core/util/wall_clock.h"

namespace placegrasp {
namespace {

// The caller's report (or a local one), emptied for a build by `method`.
SensingReport& Fresh(SensingReport* report, SensedFieldMethod method) {
  *report = SensingReport();
  report->method = method;
  return *report;
}

}  // namespace

PointCloud BackProject(const DepthImage& image, bool masked_only, double max_jump) {
  const int w = image.intrinsics.width, h = image.intrinsics.height;
  PointCloud cloud;
  const auto usable = [&](int u, int v, double z) {
    const double d = image.Depth(u, v);
    return d > 0 && std::abs(d - z) <= max_jump;
  };
  for (int v = 1; v + 1 < h; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      const size_t i = static_cast<size_t>(v) * w + u;
      const double z = image.depth[i];
      if (!(z > 0) || (masked_only && !image.mask[i])) continue;
      if (!usable(u - 1, v, z) || !usable(u + 1, v, z) || !usable(u, v - 1, z) ||
          !usable(u, v + 1, z)) {
        continue;
      }
      const Eigen::Vector3d p = image.BackProject(u, v);
      const Eigen::Vector3d du = image.BackProject(u + 1, v) - image.BackProject(u - 1, v);
      const Eigen::Vector3d dv = image.BackProject(u, v + 1) - image.BackProject(u, v - 1);
      Eigen::Vector3d n = du.cross(dv);
      if (!(n.norm() > 0)) continue;
      n.normalize();
      if (n.dot(image.X_WC.translation() - p) < 0) n = -n;
      cloud.points.push_back(p);
      cloud.normals.push_back(n);
    }
  }
  return cloud;
}

PointCloud SensedPoints(const SensorData& data, bool masked_only) {
  PointCloud cloud = data.cloud;
  for (const DepthImage& view : data.views) {
    PointCloud seen = BackProject(view, masked_only);
    if (!cloud.points.empty() && !cloud.has_normals()) seen.normals.clear();
    cloud.Append(seen);
  }
  return cloud;
}

EnvironmentPart BuildSensedEnvironment(const SensorData& data, const SensingOptions& options,
                                       SensingReport* report) {
  const auto start = std::chrono::steady_clock::now();
  SensingReport local;
  SensingReport& r = Fresh(report ? report : &local, options.method);
  EnvironmentPart part;
  part.X_WP = Eigen::Isometry3d::Identity();
  part.sensed = true;
  if (options.method == SensedFieldMethod::kPoisson) {
    const PointCloud cloud = SensedPoints(data, false);
    part.shape = EnvironmentPart::Shape::kMesh;
    part.mesh = ReconstructSurface(cloud, options.poisson, "the sensed environment", &r.poisson);
    part.name = "sensed environment (poisson)";
    part.mesh_path =
        "Poisson reconstruction of " + std::to_string(r.poisson.used_points) + " sensed points";
    r.triangles = part.mesh.faces.size();
    r.seconds = SecondsSince(start);
    return part;
  }
  if (!data.cloud.points.empty()) {
    throw std::invalid_argument(
        "environment `points:` entries have no viewpoint, so TSDF fusion cannot use them; give "
        "posed `depth:` images, or set sensing.method: poisson");
  }
  if (data.views.empty()) {
    throw std::invalid_argument(
        "sensing.method tsdf needs at least one environment `depth:` image");
  }
  TsdfOptions tsdf = options.tsdf;
  if (tsdf.region.isEmpty()) {
    for (const DepthImage& view : data.views) {
      for (int v = 0; v < view.intrinsics.height; ++v) {
        for (int u = 0; u < view.intrinsics.width; ++u) {
          if (view.Depth(u, v) > 0) tsdf.region.extend(view.BackProject(u, v));
        }
      }
    }
    if (tsdf.region.isEmpty()) {
      throw std::invalid_argument("the environment depth images hold no depth at all");
    }
    tsdf.region.min().array() -= options.region_padding;
    tsdf.region.max().array() += options.region_padding;
  }
  TsdfVolume volume(tsdf);
  ProgressBar bar("tsdf fusion (views)", static_cast<long>(data.views.size()), options.progress);
  for (const DepthImage& view : data.views) volume.Integrate(view), bar.Advance();
  const std::vector<std::uint8_t> occupied = volume.Occupancy(options.unobserved_occupied);
  r.region = tsdf.region;
  r.truncation = volume.truncation();
  r.voxels = occupied.size();
  for (size_t n = 0; n < occupied.size(); ++n) {
    r.occupied_voxels += occupied[n];
    r.unobserved_voxels += volume.weight(n) == 0;
  }
  if (volume.lattice().dims.minCoeff() < 2) {
    throw std::invalid_argument("sensing.region must be at least two voxels wide on every axis");
  }
  auto field = std::make_shared<OccupancySdf>(volume.lattice(), occupied);
  part.shape = EnvironmentPart::Shape::kField;
  part.mesh = field->BoundaryMesh();
  part.field_pieces = field->RepresentativePoints();
  part.field = field;
  part.name = "sensed environment (tsdf)";
  part.mesh_path = "TSDF of " + std::to_string(data.views.size()) + " depth images";
  r.triangles = part.mesh.faces.size();
  r.seconds = SecondsSince(start);
  return part;
}

TriangleMesh ReconstructSensedObject(const SensorData& data, const SensingOptions& options,
                                     SensingReport* report) {
  const auto start = std::chrono::steady_clock::now();
  SensingReport local;
  SensingReport& r = Fresh(report ? report : &local, SensedFieldMethod::kPoisson);
  const PointCloud cloud = SensedPoints(data, true);
  if (cloud.points.empty()) {
    throw std::invalid_argument("the object's depth images show no masked pixel with depth");
  }
  TriangleMesh mesh = ReconstructSurface(cloud, options.poisson, "the sensed object", &r.poisson);
  r.triangles = mesh.faces.size();
  r.seconds = SecondsSince(start);
  return mesh;
}

}  // namespace placegrasp
