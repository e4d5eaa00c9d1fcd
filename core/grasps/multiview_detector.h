#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/geometry/triangle_mesh.h"
#include "core/grasps/antipodal_check.h"
#include "core/grasps/grasp.h"
#include "core/grasps/gripper.h"
#include "core/sensing/depth_camera.h"

namespace placegrasp {

/// Settings of the multi-view planar detector (the stand-in for the paper's GG-CNN).
struct MultiviewOptions {
  int count = 200;                  ///< grasps returned over all views
  std::uint64_t seed = 0;           ///< draws the grasp depths within their admissible intervals
  int views = 3;                    ///< one from the top, views − 1 from the sides
  int resolution = 256;             ///< pixels along each side of a view
  double side_azimuth = 0;          ///< azimuth of the first side view from +x_W [rad]
  double side_elevation = 0;        ///< side views look down at this angle [rad]
  int angles = 16;                  ///< grasp-line angles tried over [0, π)
  double friction = 0.5;            ///< μ of the contact cone in the image plane
  double finger_margin = 0.003;     ///< opening beyond the contact width, each side [m]
  double min_width = 0.002;         ///< thinner contact pairs are noise [m]
  double min_contact = 0.006;       ///< fingertips reach this far past the deeper contact [m]
  double depth_step = 0.005;        ///< a neighbour this much deeper is free space [m]
  double depth_clearance = 0.003;   ///< fingers and palm stay this far from seen surfaces [m]
  int nms_radius = 1;               ///< a kept grasp is the best within this many pixels
  int depths = 4;                   ///< 6-DoF grasps lifted from each planar grasp
  double approach_distance = 0.05;  ///< pre-grasp retreat checked against the support [m]
  /// @throws std::invalid_argument naming the first field out of range.
  void Validate() const;
};

/// One view's grasp in image terms: the grasp line's centre (u, v) in pixels and angle in the
/// image, the contacts' camera-frame points, the opening width (contacts plus finger margins)
/// and quality, and the interval of admissible TCP depths (camera z) from the depth image.
struct PlanarGrasp {
  int u = 0, v = 0;
  double angle = 0;
  Eigen::Vector3d contact_plus_C, contact_minus_C;
  double width = 0, quality = 0;
  double tcp_depth_min = 0, tcp_depth_max = 0;
};

/// What happened in one view: planar grasps found, 6-DoF grasps lifted from them and examined
/// (best first, until the view had `count`), why examined ones were dropped, and how many made
/// the final selection.
struct ViewReport {
  std::string name;
  int planar = 0, examined = 0;
  int below_support = 0, holds_seen_point = 0, failed_verification = 0;
  int chosen = 0;
};
struct MultiviewReport {
  std::vector<ViewReport> views;
};

/// The detector's cameras around an object (world frame): one looking down −z_W, then
/// views − 1 from the sides, spread evenly over 180° of azimuth from side_azimuth, all aimed at
/// the centre of the object's bounding sphere from ten radii away (nearly orthographic), the
/// sphere filling the image.
std::vector<std::pair<CameraIntrinsics, Eigen::Isometry3d>> DetectorCameras(
    const TriangleMesh& mesh_W, const MultiviewOptions& options);

/// Grasp quality, angle and width maps computed analytically from one depth image, reduced to
/// the best grasps at least nms_radius + 1 pixels apart (greedy non-maximum suppression, best
/// first). For each object pixel and angle the grasp line runs both
/// ways to the first pixel that is free space (off the mask, or a jump deeper than depth_step;
/// a jump nearer ends the line as blocked);
/// the line is kept, at its midpoint pixel, when its width fits the opening, the object's edge
/// normals at both contacts lie within the friction cone of the line (from the mask around each
/// contact), and the depth image leaves room for the fingers beside the contacts and the palm
/// above them (an admissible TCP depth exists). Quality is the friction-cone alignment, weighed
/// by how much depth room is left. Pixels without mask but with depth (other bodies, in sensed
/// images) count as obstacles.
std::vector<PlanarGrasp> DetectPlanarGrasps(const DepthImage& image, const GripperGeometry& gripper,
                                            const MultiviewOptions& options);

/// The 6-DoF grasp (world) of a planar grasp at TCP camera depth `tcp_depth`: the approach z_G
/// along the view ray through the contacts' midpoint, the closing axis y_G the image line
/// direction made perpendicular to it.
Grasp LiftPlanarGrasp(const DepthImage& image, const PlanarGrasp& planar, double tcp_depth);

/// The multi-view detector: renders the object (mesh in O, at X_WO0) from DetectorCameras,
/// detects planar grasps in each view, lifts each at `depths` TCP depths (one drawn, seeded, from
/// each equal slice of its admissible interval, shallow first), and drops those whose gripper
/// would hold a surface point seen in any view inside a box, would reach under the support
/// (SupportUnder) on its way in, or fails CheckAntipodal on the mesh (the depth images cannot
/// show how a wall continues below its top). Returns up to `count` grasps, the best
/// count/views of each view first and then the best of the rest; `source` names the view
/// ("multiview view 1/3 (top)"). The same seed gives the same grasps. `report`, when given,
/// receives what each view found and dropped.
std::vector<Grasp> DetectMultiviewGrasps(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_WO0,
                                         const GripperGeometry& gripper,
                                         const MultiviewOptions& options,
                                         MultiviewReport* report = nullptr);

/// The detector's second half on given views of an object whose mesh (in O, at X_WO0) is known
/// or reconstructed: DetectGraspsInViews with the support under the mesh, every grasp also held
/// to CheckAntipodal on the mesh. DetectMultiviewGrasps calls it with rendered views; a sensed
/// object's masked depth images go here with its Poisson surface.
std::vector<Grasp> DetectGraspsInViewsOfMesh(
    const std::vector<DepthImage>& views, const std::vector<std::string>& view_names,
    const MeshSdf& object_O, const Eigen::Isometry3d& X_WO0, const GripperGeometry& gripper,
    const MultiviewOptions& options, MultiviewReport* report = nullptr);

/// An extra test a lifted grasp must pass (true = keep); called from several threads at once.
using GraspVerifier = std::function<bool(const Grasp&)>;

/// Runs DetectPlanarGrasps and lifting on given depth images (views of the same object, world
/// poses known), as DetectMultiviewGrasps does on rendered ones; `verify`, when given, is a
/// further test every kept grasp passes.
std::vector<Grasp> DetectGraspsInViews(const std::vector<DepthImage>& views,
                                       const std::vector<std::string>& view_names,
                                       const GripperGeometry& gripper, const SupportPlane& support,
                                       const MultiviewOptions& options,
                                       const GraspVerifier& verify = nullptr,
                                       MultiviewReport* report = nullptr);

}  // namespace placegrasp
