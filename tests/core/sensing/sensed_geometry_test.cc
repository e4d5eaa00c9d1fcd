#include "core/sensing/sensed_geometry.h"

#include <gtest/gtest.h>

#include <random>

#include "core/geometry/procedural_meshes.h"
#include "core/sdf/mesh_sdf.h"
#include "core/sdf/primitive_sdf.h"
#include "core/sensing/simulated_camera.h"

namespace placegrasp {
namespace {

constexpr double kVoxel = 0.004;

// A sphere (r 4 cm) and a box standing clear of each other above a floor plate, seen by four
// cameras around and one from above: the floor catches the rays that pass the bodies, so the
// free space around them is observed.
struct TestScene {
  Eigen::Vector3d sphere_centre{-0.05, 0.0, 0.06};
  double sphere_radius = 0.04;
  Eigen::Vector3d box_centre{0.07, 0.02, 0.035}, box_size{0.05, 0.08, 0.07};
  Eigen::Vector3d floor_centre{0, 0, -0.01}, floor_size{0.4, 0.4, 0.02};

  TriangleMesh Mesh() const {
    TriangleMesh mesh = SphereMesh(sphere_radius, 64).Transformed(Translate(sphere_centre));
    mesh.Append(BoxMesh(box_size).Transformed(Translate(box_centre)));
    mesh.Append(BoxMesh(floor_size).Transformed(Translate(floor_centre)));
    return mesh;
  }
  double Distance(const Eigen::Vector3d& p) const {
    const BoxSdf box(box_size), floor(floor_size);
    return std::min({(p - sphere_centre).norm() - sphere_radius, box.Distance(p - box_centre),
                     floor.Distance(p - floor_centre)});
  }
  static Eigen::Isometry3d Translate(const Eigen::Vector3d& t) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = t;
    return pose;
  }
};

SensorData Views(const TestScene& scene, double noise_level) {
  const MeshSdf mesh(scene.Mesh(), "test scene");
  const Eigen::AlignedBox3d bodies(Eigen::Vector3d(-0.1, -0.06, 0),
                                   Eigen::Vector3d(0.1, 0.06, 0.1));
  auto cameras = SurroundingCameras(bodies, 4);
  cameras.emplace_back(cameras.front().first,
                       LookAt({0.01, 0.02, 0.45}, bodies.center(), Eigen::Vector3d::UnitY()));
  DepthNoise noise;
  noise.level = noise_level;
  SensorData data;
  for (size_t c = 0; c < cameras.size(); ++c) {
    data.views.push_back(
        SimulateDepth(mesh, nullptr, cameras[c].first, cameras[c].second, noise, c));
    data.view_names.push_back("camera " + std::to_string(c));
  }
  return data;
}

SensingOptions TsdfSettings() {
  SensingOptions options;
  options.tsdf.region =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.12, -0.1, -0.02), Eigen::Vector3d(0.12, 0.1, 0.12));
  options.tsdf.voxel = kVoxel;
  return options;
}

// Conservative: the ESDF's lower bound never exceeds the true distance by more than the
// discretisation of the surface into voxels ((√3/2)·h, every body point lies within that of an
// occupied voxel centre when depth is exact). Accurate: near the seen surfaces (within 2 cm,
// above the floor, outside the sphere's shadow) the ESDF is within 1.5 voxels of the truth.
TEST(BuildSensedEnvironment, TsdfOfASphereAndABoxMatchesTheirAnalyticDistance) {
  const TestScene scene;
  SensingReport report;
  const EnvironmentPart part = BuildSensedEnvironment(Views(scene, 0.0), TsdfSettings(), &report);
  ASSERT_EQ(part.shape, EnvironmentPart::Shape::kField);
  EXPECT_TRUE(part.sensed);
  EXPECT_GT(report.occupied_voxels, 0u);
  EXPECT_GE(part.field_pieces.size(), 1u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  const Eigen::AlignedBox3d box = report.region;
  int near = 0, accurate = 0;
  double worst_excess = -1;
  for (int s = 0; s < 20000; ++s) {
    const Eigen::Vector3d p =
        box.min() + box.sizes().cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    const double truth = scene.Distance(p);
    const double lower = part.field->LowerBound(p);
    worst_excess = std::max(worst_excess, lower - truth);
    ASSERT_LE(lower, truth + 0.5 * std::sqrt(3.0) * kVoxel + 1e-9) << p.transpose();
    const bool seen = p.z() > 0.005 && std::abs(truth) < 0.02 &&
                      (p - scene.sphere_centre).head<2>().norm() > scene.sphere_radius;
    if (!seen) continue;
    ++near;
    accurate += std::abs(part.field->Distance(p) - truth) <= 1.5 * kVoxel;
  }
  EXPECT_GT(near, 500);
  EXPECT_GE(accurate, 0.97 * near) << accurate << " of " << near;
  RecordProperty("worst_lower_bound_excess_mm", std::to_string(1e3 * worst_excess));
}

TEST(BuildSensedEnvironment, NoisyDepthStillFindsTheBodies) {
  const TestScene scene;
  const EnvironmentPart part = BuildSensedEnvironment(Views(scene, 1.0), TsdfSettings());
  EXPECT_LT(part.field->Distance(scene.sphere_centre), 0);
  EXPECT_LT(part.field->Distance(scene.box_centre), 0);
  EXPECT_GT(part.field->Distance(scene.sphere_centre + Eigen::Vector3d(0, 0, 0.07)), 0.015);
}

TEST(BuildSensedEnvironment, PoissonReconstructsTheSameBodies) {
  const TestScene scene;
  SensingOptions options = TsdfSettings();
  options.method = SensedFieldMethod::kPoisson;
  options.poisson.cell = kVoxel;
  SensingReport report;
  const EnvironmentPart part = BuildSensedEnvironment(Views(scene, 0.0), options, &report);
  ASSERT_EQ(part.shape, EnvironmentPart::Shape::kMesh);
  EXPECT_GT(report.poisson.solve_seconds, 0);
  const MeshSdf field(part.mesh, "reconstruction");
  EXPECT_LT(field.Distance(scene.sphere_centre), 0);
  EXPECT_LT(field.Distance(scene.box_centre), 0);
  // The upper half of the sphere is seen from every side: its surface is within 3 mm.
  for (int s = 0; s < 50; ++s) {
    const double a = 2 * M_PI * s / 50;
    const Eigen::Vector3d p =
        scene.sphere_centre +
        scene.sphere_radius * Eigen::Vector3d(0.6 * std::cos(a), 0.6 * std::sin(a), 0.8);
    EXPECT_NEAR(field.Distance(p), 0.0, 0.003) << p.transpose();
  }
  // CGAL's mesher draws its initial points at random: the same views give the same mesh.
  const EnvironmentPart again = BuildSensedEnvironment(Views(scene, 0.0), options);
  EXPECT_EQ(again.mesh.vertices, part.mesh.vertices);
  EXPECT_EQ(again.mesh.faces, part.mesh.faces);
  {
    std::cerr << again.mesh.faces.size() << " vs " << part.mesh.faces.size() << "\n";
    int shown = 0;
    for (size_t i = 0; i < std::min(again.mesh.faces.size(), part.mesh.faces.size()) && shown < 6;
         ++i)
      if (again.mesh.faces[i] != part.mesh.faces[i]) {
        std::cerr << "DIFF " << i << ": " << again.mesh.faces[i].transpose() << " | "
                  << part.mesh.faces[i].transpose() << " at "
                  << part.mesh.vertices[part.mesh.faces[i][0]].transpose() << "\n";
        ++shown;
      }
  }
}

TEST(BuildSensedEnvironment, RefusesWhatItCannotFuse) {
  SensorData data;
  data.cloud.points = {Eigen::Vector3d::Zero()};
  EXPECT_THROW(BuildSensedEnvironment(data, TsdfSettings()), std::invalid_argument);
  EXPECT_THROW(BuildSensedEnvironment(SensorData(), TsdfSettings()), std::invalid_argument);
}

TEST(BackProject, GivesCameraFacingNormalsOfAPlane) {
  DepthImage image;
  image.intrinsics.width = image.intrinsics.height = 20;
  image.intrinsics.fx = image.intrinsics.fy = 20, image.intrinsics.cx = image.intrinsics.cy = 9.5;
  image.X_WC = LookAt({0, 0, 1}, {0, 0, 0}, {0, 1, 0});
  image.depth.assign(400, 1.0f);
  image.mask.assign(400, 0);
  image.mask[10 * 20 + 10] = 1;
  const PointCloud all = BackProject(image, false), masked = BackProject(image, true);
  EXPECT_EQ(all.points.size(), 18u * 18u);  // border pixels lack a neighbour
  ASSERT_EQ(masked.points.size(), 1u);
  for (size_t i = 0; i < all.points.size(); ++i) {
    EXPECT_NEAR(all.points[i].z(), 0.0, 1e-6);
    EXPECT_TRUE(all.normals[i].isApprox(Eigen::Vector3d::UnitZ(), 1e-6));
  }
}

}  // namespace
}  // namespace placegrasp
