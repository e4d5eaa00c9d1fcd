#include "core/sensing/depth_camera.h"

#include <gtest/gtest.h>

#include "core/geometry/procedural_meshes.h"

namespace placegrasp {
namespace {

CameraIntrinsics Intrinsics() {
  CameraIntrinsics k;
  k.width = 64, k.height = 48, k.fx = k.fy = 60, k.cx = 31.5, k.cy = 23.5;
  return k;
}

// A camera 0.5 m above a 0.2 × 0.1 × 0.06 box looking down sees its top face at depth 0.47 m,
// exactly on the pixels whose rays pass within the face.
TEST(RenderDepth, ABoxSeenFromAboveMatchesItsAnalyticDepth) {
  const MeshSdf box(BoxMesh(Eigen::Vector3d(0.2, 0.1, 0.06)), "box");
  const Eigen::Isometry3d X_WC = LookAt({0, 0, 0.5}, {0, 0, 0}, {0, 1, 0});
  const DepthImage image = RenderDepth(box, Intrinsics(), X_WC);
  int seen = 0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      const Eigen::Vector3d ray_W = X_WC.linear() * image.PixelRay(u, v);  // z_W = −1 per unit z_C
      const Eigen::Vector3d on_top = X_WC.translation() + 0.47 * ray_W;
      const bool inside = std::abs(on_top.x()) < 0.1 - 1e-6 && std::abs(on_top.y()) < 0.05 - 1e-6;
      const bool outside = std::abs(on_top.x()) > 0.1 + 1e-6 || std::abs(on_top.y()) > 0.05 + 1e-6;
      if (inside) {
        ++seen;
        EXPECT_NEAR(image.Depth(u, v), 0.47, 1e-6) << u << "," << v;
        EXPECT_TRUE(image.BackProject(u, v).isApprox(on_top, 1e-6));
      } else if (outside) {
        // Beside the top face the ray may still meet a side face lower down, or nothing.
        EXPECT_TRUE(image.Depth(u, v) == 0 || image.Depth(u, v) > 0.47) << u << "," << v;
      }
      EXPECT_EQ(image.mask[v * 64 + u], image.Depth(u, v) > 0 ? 1 : 0);
    }
  }
  EXPECT_GT(seen, 100);
}

// A cylinder (radius 5 cm, axis along z) seen from the side at 0.4 m: the depth of the row
// through the axis is 0.4 − sqrt(r² − x²) along each ray, up to the tessellation's sagitta.
TEST(RenderDepth, ACylinderSeenFromTheSideMatchesItsAnalyticDepth) {
  const double r = 0.05;
  const int segments = 256;
  const MeshSdf cylinder(CylinderMesh(r, 0.3, segments), "cylinder");
  const Eigen::Isometry3d X_WC = LookAt({0, -0.4, 0}, {0, 0, 0}, {0, 0, 1});
  const DepthImage image = RenderDepth(cylinder, Intrinsics(), X_WC);
  const double sagitta = r * (1 - std::cos(M_PI / segments));
  int checked = 0;
  for (int v = 0; v < 48; ++v) {
    for (int u = 0; u < 64; ++u) {
      // Ray from (0, −0.4, 0) along d; intersect x² + y² = r² analytically.
      const Eigen::Vector3d d = X_WC.linear() * image.PixelRay(u, v);
      const Eigen::Vector3d o = X_WC.translation();
      const double a = d.x() * d.x() + d.y() * d.y(), b = 2 * (o.x() * d.x() + o.y() * d.y());
      const double c = o.x() * o.x() + o.y() * o.y() - r * r;
      const double disc = b * b - 4 * a * c;
      if (disc < 1e-6) continue;  // grazing rays: the polygon and the circle may disagree
      const double t = (-b - std::sqrt(disc)) / (2 * a);  // depth, since d has z_C = 1
      if (std::abs(o.z() + t * d.z()) > 0.14) continue;   // beyond the caps
      // The polygon lies within the sagitta of the circle, radially; along a ray meeting the
      // surface at incidence cos γ = |n·d̂| that is sagitta / cos γ, and depth = distance / |d|.
      const Eigen::Vector3d p = o + t * d;
      const double cos_incidence =
          std::abs(Eigen::Vector3d(p.x(), p.y(), 0).normalized().dot(d.normalized()));
      if (cos_incidence < 0.2) continue;  // near the silhouette
      ++checked;
      EXPECT_NEAR(image.Depth(u, v), t, sagitta / cos_incidence / d.norm() + 1e-6) << u << "," << v;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(RenderDepth, RejectsBadCameras) {
  const MeshSdf box(BoxMesh(Eigen::Vector3d(0.2, 0.1, 0.06)), "box");
  CameraIntrinsics k = Intrinsics();
  k.fx = 0;
  EXPECT_THROW(RenderDepth(box, k, Eigen::Isometry3d::Identity()), std::invalid_argument);
  Eigen::Isometry3d skew = Eigen::Isometry3d::Identity();
  skew.linear()(0, 1) = 0.3;
  EXPECT_THROW(RenderDepth(box, Intrinsics(), skew), std::invalid_argument);
  EXPECT_THROW(LookAt({0, 0, 1}, {0, 0, 0}, {0, 0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace placegrasp
