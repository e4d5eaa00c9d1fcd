#include "core/grasps/multiview_detector.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "core/grasps/held_grasp.h"
#include "core/sdf/mesh_sdf.h"

namespace placegrasp {

void MultiviewOptions::Validate() const {
  const auto require = [](bool ok, const char* message) {
    if (!ok) throw std::invalid_argument(std::string("multiview detector: ") + message);
  };
  const auto finite_non_negative = [](double x) { return std::isfinite(x) && x >= 0; };
  require(count > 0, "count must be positive");
  require(views >= 1 && views <= 64, "views must be between 1 and 64");
  require(resolution >= 16 && resolution <= 1024, "resolution must be between 16 and 1024 pixels");
  require(std::isfinite(side_azimuth), "side_azimuth must be finite");
  require(std::isfinite(side_elevation) && std::abs(side_elevation) < 1.5,
          "side_elevation must lie within ±1.5 rad (the top view looks straight down)");
  require(angles >= 1 && angles <= 180, "angles must be between 1 and 180");
  require(friction > 0 && std::isfinite(friction), "friction must be positive");
  require(finite_non_negative(finger_margin) && finite_non_negative(min_width) &&
              finite_non_negative(min_contact) && finite_non_negative(depth_clearance) &&
              finite_non_negative(approach_distance),
          "finger_margin, min_width, min_contact, depth_clearance and approach_distance must be "
          "≥ 0");
  require(depth_step > 0 && std::isfinite(depth_step), "depth_step must be positive");
  require(nms_radius >= 0 && nms_radius <= 64, "nms_radius must be between 0 and 64 pixels");
  require(depths >= 1 && depths <= 16, "depths must be between 1 and 16");
}

std::vector<std::pair<CameraIntrinsics, Eigen::Isometry3d>> DetectorCameras(
    const TriangleMesh& mesh_W, const MultiviewOptions& options) {
  options.Validate();
  if (mesh_W.vertices.empty()) throw std::invalid_argument("the object mesh is empty");
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& v : mesh_W.vertices) box.extend(v);
  const Eigen::Vector3d centre = box.center();
  const double radius = std::max(0.5 * box.diagonal().norm(), 1e-6);
  // Nearly orthographic: walls along the view then barely show, so their tops end in a clear
  // depth jump, as a finger sliding down them needs.
  const double distance = 10 * radius;
  CameraIntrinsics intrinsics;
  intrinsics.width = intrinsics.height = options.resolution;
  intrinsics.cx = intrinsics.cy = 0.5 * (options.resolution - 1);
  // The sphere's silhouette has half-angle asin(1/10); 5% border.
  intrinsics.fx = intrinsics.fy =
      0.5 * options.resolution / (std::tan(std::asin(radius / distance)) * 1.05);
  std::vector<std::pair<CameraIntrinsics, Eigen::Isometry3d>> cameras;
  cameras.emplace_back(intrinsics, LookAt(centre + distance * Eigen::Vector3d::UnitZ(), centre,
                                          Eigen::Vector3d::UnitY()));
  for (int k = 0; k + 1 < options.views; ++k) {
    const double azimuth = options.side_azimuth + M_PI * k / (options.views - 1);
    const double e = options.side_elevation;
    const Eigen::Vector3d direction(std::cos(azimuth) * std::cos(e),
                                    std::sin(azimuth) * std::cos(e), std::sin(e));
    cameras.emplace_back(intrinsics,
                         LookAt(centre + distance * direction, centre, Eigen::Vector3d::UnitZ()));
  }
  return cameras;
}

namespace {

constexpr float kFree = std::numeric_limits<float>::infinity();

void CheckImageSize(const DepthImage& image) {
  const size_t pixels = static_cast<size_t>(image.intrinsics.width) * image.intrinsics.height;
  if (image.intrinsics.width <= 0 || image.intrinsics.height <= 0 || image.depth.size() != pixels ||
      image.mask.size() != pixels) {
    throw std::invalid_argument("the depth image's size does not match its intrinsics");
  }
}

// Read access to one depth image in pixel terms.
class ImageView {
 public:
  explicit ImageView(const DepthImage& image)
      : image_(image), w_(image.intrinsics.width), h_(image.intrinsics.height) {}
  bool InImage(int u, int v) const { return u >= 0 && v >= 0 && u < w_ && v < h_; }
  bool Object(int u, int v) const {
    return InImage(u, v) && image_.mask[static_cast<size_t>(v) * w_ + u] != 0;
  }
  float Depth(int u, int v) const { return image_.Depth(u, v); }
  // What a finger or the palm must stay in front of: any seen surface; unseen counts as free.
  float Obstacle(int u, int v) const {
    if (!InImage(u, v)) return kFree;
    const float z = Depth(u, v);
    return z > 0 ? z : kFree;
  }
  Eigen::Vector3d Point_C(int u, int v) const {
    return static_cast<double>(Depth(u, v)) * image_.PixelRay(u, v);
  }
  double Focal() const { return 0.5 * (image_.intrinsics.fx + image_.intrinsics.fy); }

 private:
  const DepthImage& image_;
  int w_, h_;
};

// The outward edge normal of the object region at contact pixel (u, v), in the image: away
// from the centroid of the pixels around it that belong to the same surface (on the mask and
// no deeper than a depth step). Zero when the window is balanced (no edge).
Eigen::Vector2d EdgeNormal(const ImageView& view, int u, int v, double depth_step) {
  constexpr int kWindow = 2;
  const double limit = view.Depth(u, v) + depth_step;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int dv = -kWindow; dv <= kWindow; ++dv) {
    for (int du = -kWindow; du <= kWindow; ++du) {
      if (view.Object(u + du, v + dv) && view.Depth(u + du, v + dv) <= limit) {
        sum += Eigen::Vector2d(du, dv);
      }
    }
  }
  return sum.norm() > 1e-9 ? Eigen::Vector2d(-sum.normalized()) : Eigen::Vector2d::Zero();
}

// The nearest surface seen over a rectangle in the image: `along` ∈ [a0, a1] pixels on the line
// from `origin` in direction d, `across` ∈ [−half_across, half_across] pixels.
float NearestInRectangle(const ImageView& view, const Eigen::Vector2d& origin,
                         const Eigen::Vector2d& d, double a0, double a1, double half_across) {
  const Eigen::Vector2d e(-d.y(), d.x());
  float nearest = kFree;
  for (double a = a0; a <= a1 + 1e-9; a += 1.0) {
    for (double b = -half_across; b <= half_across + 1e-9; b += 1.0) {
      const Eigen::Vector2d q = origin + a * d + b * e;
      nearest = std::min(nearest, view.Obstacle(static_cast<int>(std::lround(q.x())),
                                                static_cast<int>(std::lround(q.y()))));
    }
  }
  return nearest;
}

// The grasp line through object pixel (u, v) at angle `angle`, or quality 0 when none.
PlanarGrasp GraspLineAt(const ImageView& view, int u, int v, double angle,
                        const GripperGeometry& gripper, const MultiviewOptions& options) {
  PlanarGrasp grasp;
  grasp.u = u, grasp.v = v, grasp.angle = angle;
  const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d p(u, v);
  const double focal = view.Focal();
  const int max_steps = static_cast<int>(std::ceil(gripper.max_opening * focal / view.Depth(u, v)));
  // Walk to the last pixel of the same surface each way.
  const auto walk = [&](double sign, int* last_u, int* last_v) {
    int lu = u, lv = v;
    for (int t = 1; t <= max_steps + 1; ++t) {
      const Eigen::Vector2d q = p + sign * t * d;
      const int qu = static_cast<int>(std::lround(q.x())),
                qv = static_cast<int>(std::lround(q.y()));
      if (qu == lu && qv == lv) continue;
      if (!view.Object(qu, qv) || view.Depth(qu, qv) > view.Depth(lu, lv) + options.depth_step) {
        *last_u = lu, *last_v = lv;
        return t - 1;
      }
      // A step up is a taller part in the way of the finger.
      if (view.Depth(qu, qv) < view.Depth(lu, lv) - options.depth_step) return -1;
      lu = qu, lv = qv;
    }
    return -1;  // longer than the opening
  };
  int pu = u, pv = v, mu = u, mv = v;
  const int t_plus = walk(1, &pu, &pv), t_minus = walk(-1, &mu, &mv);
  // Each line is decided once, at its midpoint pixel.
  if (t_plus < 0 || t_minus < 0 || std::abs(t_plus - t_minus) > 1) return grasp;

  const Eigen::Vector3d plus_C = view.Point_C(pu, pv), minus_C = view.Point_C(mu, mv);
  const Eigen::Vector3d z = (0.5 * (plus_C + minus_C)).normalized();
  const Eigen::Vector3d line_C(d.x(), d.y(), 0);
  const Eigen::Vector3d y = (line_C - line_C.dot(z) * z).normalized();
  const double contact_width = (plus_C - minus_C).dot(y);
  const double width = contact_width + 2 * options.finger_margin;
  if (contact_width < options.min_width || width > gripper.max_opening) return grasp;

  const double cos_cone = std::cos(std::atan(options.friction));
  const double alignment = std::min(EdgeNormal(view, pu, pv, options.depth_step).dot(d),
                                    -EdgeNormal(view, mu, mv, options.depth_step).dot(d));
  if (alignment < cos_cone) return grasp;

  // Room in depth: fingers beside the contacts, palm above the line (DESIGN §2 boxes).
  const double z_deep = std::max(plus_C.z(), minus_C.z());
  const double z_shallow = std::min(plus_C.z(), minus_C.z());
  const double px = focal / z_shallow;  // pixels per metre near the contacts
  const double half_length = 0.5 * gripper.finger_length;
  const Eigen::Vector2d plus_px(pu, pv), minus_px(mu, mv);
  const double f0 = options.finger_margin * px, f1 = f0 + gripper.finger_thickness * px + 1;
  const double finger_half = 0.5 * gripper.finger_width * px + 1;
  const float fingers = std::min(NearestInRectangle(view, plus_px, d, f0, f1, finger_half),
                                 NearestInRectangle(view, minus_px, -d, f0, f1, finger_half));
  const Eigen::Vector2d centre = 0.5 * (plus_px + minus_px);
  const double palm_along = 0.5 * gripper.palm_size.y() * px + 1;
  const float palm = NearestInRectangle(view, centre, d, -palm_along, palm_along,
                                        0.5 * gripper.palm_size.x() * px + 1);
  const double lowest = z_deep + options.min_contact - half_length;
  const double highest = std::min(fingers - options.depth_clearance - half_length,
                                  palm - options.depth_clearance + half_length);
  if (!(highest >= lowest)) return grasp;

  grasp.contact_plus_C = plus_C, grasp.contact_minus_C = minus_C;
  grasp.width = width;
  grasp.tcp_depth_min = lowest, grasp.tcp_depth_max = highest;
  const double room = std::min(1.0, (highest - lowest) / half_length);
  grasp.quality = (alignment - cos_cone) / (1 - cos_cone) * (0.5 + 0.5 * room);
  return grasp;
}

}  // namespace

std::vector<PlanarGrasp> DetectPlanarGrasps(const DepthImage& image, const GripperGeometry& gripper,
                                            const MultiviewOptions& options) {
  options.Validate();
  gripper.Validate();
  CheckImageSize(image);
  const int w = image.intrinsics.width, h = image.intrinsics.height;
  const ImageView view(image);
  // The quality map: the best line per midpoint pixel over all angles.
  std::vector<PlanarGrasp> best(static_cast<size_t>(w) * h);
  tbb::parallel_for(0, h, [&](int v) {
    for (int u = 0; u < w; ++u) {
      if (!view.Object(u, v) || !(view.Depth(u, v) > 0)) continue;
      PlanarGrasp& cell = best[static_cast<size_t>(v) * w + u];
      for (int k = 0; k < options.angles; ++k) {
        const PlanarGrasp g = GraspLineAt(view, u, v, M_PI * k / options.angles, gripper, options);
        if (g.quality > cell.quality) cell = g;
      }
    }
  });
  // Greedy non-maximum suppression: best first, each kept grasp suppressing the others within
  // the radius, so that a ridge of good grasps (a rim, a handle bar) yields evenly spaced ones.
  std::vector<size_t> order;
  for (size_t i = 0; i < best.size(); ++i) {
    if (best[i].quality > 0) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return best[a].quality > best[b].quality; });
  std::vector<char> suppressed(best.size(), 0);
  std::vector<PlanarGrasp> peaks;
  const int r = options.nms_radius;
  for (size_t i : order) {
    if (suppressed[i]) continue;
    peaks.push_back(best[i]);
    const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
    for (int nv = std::max(0, v - r); nv <= std::min(h - 1, v + r); ++nv) {
      for (int nu = std::max(0, u - r); nu <= std::min(w - 1, u + r); ++nu) {
        suppressed[static_cast<size_t>(nv) * w + nu] = 1;
      }
    }
  }
  return peaks;
}

Grasp LiftPlanarGrasp(const DepthImage& image, const PlanarGrasp& planar, double tcp_depth) {
  const Eigen::Vector3d middle_C = 0.5 * (planar.contact_plus_C + planar.contact_minus_C);
  const Eigen::Vector3d z = middle_C.normalized();
  const Eigen::Vector3d line_C(std::cos(planar.angle), std::sin(planar.angle), 0);
  const Eigen::Vector3d y = (line_C - line_C.dot(z) * z).normalized();
  Eigen::Isometry3d X_CG = Eigen::Isometry3d::Identity();
  X_CG.linear() << y.cross(z), y, z;
  X_CG.translation() = middle_C + (tcp_depth - middle_C.z()) / z.z() * z;
  Grasp grasp;
  grasp.X_WG = image.X_WC * X_CG;
  grasp.width = planar.width;
  grasp.quality = planar.quality;
  return grasp;
}

namespace {

// True when some seen surface point lies deeper than `tolerance` inside the gripper.
bool HoldsSeenPointInside(const GripperModel& gripper, const Grasp& grasp,
                          const std::vector<Eigen::Vector3d>& points_W, double tolerance) {
  const Eigen::Vector3d centre_W = grasp.X_WG * gripper.BoundingSphereCentre();
  const double radius = gripper.BoundingSphereRadius();
  const GripperSdf field(gripper, grasp.width);
  const Eigen::Isometry3d X_GW = grasp.X_WG.inverse();
  for (const Eigen::Vector3d& p_W : points_W) {
    if ((p_W - centre_W).squaredNorm() > radius * radius) continue;
    if (field.Distance(X_GW * p_W) < -tolerance) return true;
  }
  return false;
}

}  // namespace

std::vector<Grasp> DetectGraspsInViews(const std::vector<DepthImage>& views,
                                       const std::vector<std::string>& view_names,
                                       const GripperGeometry& gripper, const SupportPlane& support,
                                       const MultiviewOptions& options, const GraspVerifier& verify,
                                       MultiviewReport* report) {
  options.Validate();
  if (views.empty() || view_names.size() != views.size()) {
    throw std::invalid_argument("the detector needs at least one view, each with a name");
  }
  const GripperModel model(gripper, 0.004);  // for its boxes and bounding sphere only
  std::vector<Eigen::Vector3d> seen_W;
  for (const DepthImage& image : views) {
    CheckImageSize(image);
    for (int v = 0; v < image.intrinsics.height; ++v) {
      for (int u = 0; u < image.intrinsics.width; ++u) {
        if (image.mask[static_cast<size_t>(v) * image.intrinsics.width + u] &&
            image.Depth(u, v) > 0) {
          seen_W.push_back(image.BackProject(u, v));
        }
      }
    }
  }
  // A surface point may sit on a pad (it is a contact) but not inside a box.
  constexpr double kSeenPointTolerance = 5e-4;

  std::vector<std::vector<Grasp>> accepted(views.size());
  std::vector<ViewReport> reports(views.size());
  for (size_t k = 0; k < views.size(); ++k) {
    const std::vector<PlanarGrasp> planar = DetectPlanarGrasps(views[k], gripper, options);
    ViewReport& r = reports[k];
    r.name = view_names[k];
    r.planar = static_cast<int>(planar.size());
    std::mt19937_64 rng(options.seed + 0x9E3779B97F4A7C15ull * (k + 1));
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::vector<Grasp> lifted;
    for (const PlanarGrasp& g : planar) {
      const double slice = (g.tcp_depth_max - g.tcp_depth_min) / options.depths;
      for (int s = 0; s < options.depths; ++s) {
        const double t = g.tcp_depth_min + (s + uniform(rng)) * slice;
        lifted.push_back(LiftPlanarGrasp(views[k], g, t));
        lifted.back().source = view_names[k];
      }
    }
    // Checked in parallel in chunks, kept in rank order, until this view has `count`.
    constexpr size_t kChunk = 256;
    for (size_t begin = 0;
         begin < lifted.size() && static_cast<int>(accepted[k].size()) < options.count;
         begin += kChunk) {
      const size_t end = std::min(lifted.size(), begin + kChunk);
      enum Verdict : char { kKept, kBelowSupport, kHoldsSeenPoint, kFailsVerification };
      std::vector<char> verdict(end - begin, kKept);
      tbb::parallel_for(begin, end, [&](size_t i) {
        const Grasp& g = lifted[i];
        verdict[i - begin] =
            ReachesBelowSupport(model, g.X_WG, g.width, support, options.approach_distance)
                ? kBelowSupport
            : HoldsSeenPointInside(model, g, seen_W, kSeenPointTolerance) ? kHoldsSeenPoint
            : verify && !verify(g)                                        ? kFailsVerification
                                                                          : kKept;
      });
      for (size_t i = begin; i < end && static_cast<int>(accepted[k].size()) < options.count; ++i) {
        ++r.examined;
        r.below_support += verdict[i - begin] == kBelowSupport;
        r.holds_seen_point += verdict[i - begin] == kHoldsSeenPoint;
        r.failed_verification += verdict[i - begin] == kFailsVerification;
        if (verdict[i - begin] == kKept) accepted[k].push_back(lifted[i]);
      }
    }
  }
  // Each view's best share first, so that every view is represented; then the best of the rest.
  const size_t share = (options.count + views.size() - 1) / views.size();
  std::vector<Grasp> chosen, rest;
  for (const std::vector<Grasp>& list : accepted) {
    for (size_t i = 0; i < list.size(); ++i) (i < share ? chosen : rest).push_back(list[i]);
  }
  std::stable_sort(rest.begin(), rest.end(),
                   [](const Grasp& a, const Grasp& b) { return a.quality > b.quality; });
  for (const Grasp& g : rest) {
    if (chosen.size() >= static_cast<size_t>(options.count)) break;
    chosen.push_back(g);
  }
  if (chosen.size() > static_cast<size_t>(options.count)) chosen.resize(options.count);
  std::stable_sort(chosen.begin(), chosen.end(),
                   [](const Grasp& a, const Grasp& b) { return a.quality > b.quality; });
  for (size_t i = 0; i < chosen.size(); ++i) chosen[i].id = static_cast<int>(i);
  if (report) {
    for (ViewReport& r : reports) {
      r.chosen = static_cast<int>(std::count_if(
          chosen.begin(), chosen.end(), [&](const Grasp& g) { return g.source == r.name; }));
    }
    report->views = reports;
  }
  return chosen;
}

std::vector<Grasp> DetectMultiviewGrasps(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_WO0,
                                         const GripperGeometry& gripper,
                                         const MultiviewOptions& options, MultiviewReport* report) {
  options.Validate();
  TriangleMesh mesh_W = mesh_O;
  for (Eigen::Vector3d& v : mesh_W.vertices) v = X_WO0 * v;
  // One exact field in O serves both the rendering (cameras moved into O) and the mesh test.
  const MeshSdf object_O(mesh_O, "the object mesh");
  const Eigen::Isometry3d X_O0W = X_WO0.inverse();
  const auto cameras = DetectorCameras(mesh_W, options);
  std::vector<DepthImage> views;
  std::vector<std::string> names;
  for (size_t k = 0; k < cameras.size(); ++k) {
    const Eigen::Vector3d eye = cameras[k].second.translation();
    double farthest = 0;
    for (const Eigen::Vector3d& v : mesh_W.vertices)
      farthest = std::max(farthest, (v - eye).norm());
    views.push_back(
        RenderDepth(object_O, cameras[k].first, X_O0W * cameras[k].second, 1.01 * farthest));
    views.back().X_WC = cameras[k].second;
    std::ostringstream name;
    name << "multiview view " << k + 1 << "/" << cameras.size();
    if (k == 0) {
      name << " (top)";
    } else {
      name << " (side, azimuth "
           << std::lround((options.side_azimuth + M_PI * (k - 1) / (options.views - 1)) * 180 /
                          M_PI)
           << " deg)";
    }
    names.push_back(name.str());
  }
  return DetectGraspsInViewsOfMesh(views, names, object_O, X_WO0, gripper, options, report);
}

std::vector<Grasp> DetectGraspsInViewsOfMesh(
    const std::vector<DepthImage>& views, const std::vector<std::string>& view_names,
    const MeshSdf& object_O, const Eigen::Isometry3d& X_WO0, const GripperGeometry& gripper,
    const MultiviewOptions& options, MultiviewReport* report) {
  // Every lifted grasp is also held to the mesh's antipodal test: the depth images cannot show
  // how a wall continues below its top.
  const GripperModel model(gripper, 0.004);
  AntipodalCheckOptions check;
  check.friction = options.friction;
  const GraspVerifier verify = [&](const Grasp& g) {
    return CheckAntipodal(object_O, model, HeldGrasp(X_WO0, g.X_WG).X_OG(), g.width, check).ok;
  };
  return DetectGraspsInViews(views, view_names, gripper, SupportUnder(object_O.mesh(), X_WO0),
                             options, verify, report);
}

}  // namespace placegrasp
