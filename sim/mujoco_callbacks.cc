#include "sim/mujoco_callbacks.h"

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

namespace placegrasp {
namespace {

// Keeps pairs that touch to within rounding (the box test and MuJoCo's narrow phase round
// differently at dist ≈ 0) [m].
constexpr double kSlack = 1e-6;

// The half extents, in the geom's frame, of a box that contains the geom.
Eigen::Vector3d HalfExtents(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      return {s[0], s[1], s[2]};
    case mjGEOM_SPHERE:
      return {s[0], s[0], s[0]};
    case mjGEOM_CAPSULE:
      return {s[0], s[0], s[1] + s[0]};
    case mjGEOM_CYLINDER:
      return {s[0], s[0], s[1]};
    default:
      return Eigen::Vector3d::Constant(m->geom_rbound[g]);  // a box around its sphere
  }
}

using RowMajor3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;

// True when the oriented boxes are apart along one of their six face normals (the separating
// axis test without its nine edge-edge axes, so it may keep a pair it could have rejected).
bool FaceAxesSeparate(const mjModel* m, const mjData* d, int g1, int g2, double margin) {
  const Eigen::Map<const RowMajor3> R1(d->geom_xmat + 9 * g1), R2(d->geom_xmat + 9 * g2);
  const Eigen::Vector3d e1 = HalfExtents(m, g1), e2 = HalfExtents(m, g2);
  const Eigen::Vector3d t = Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g2) -
                            Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g1);
  const Eigen::Matrix3d C = (R1.transpose() * R2).cwiseAbs();  // box 2's axes in box 1's frame
  const Eigen::Vector3d t1 = R1.transpose() * t, t2 = R2.transpose() * t;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(t1[k]) > e1[k] + C.row(k).dot(e2) + margin) return true;
    if (std::abs(t2[k]) > e2[k] + C.col(k).dot(e1) + margin) return true;
  }
  return false;
}

}  // namespace

int RejectGeomPair(const mjModel* m, mjData* d, int g1, int g2) {
  // MuJoCo's own filter (mj_contactFilter, which the callback replaces).
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
      !(m->geom_contype[g2] & m->geom_conaffinity[g1])) {
    return 1;
  }
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]];
  const int weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return 1;
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && weld1 && weld2;
  if (filter_parent && (weld1 == m->body_weldid[m->body_parentid[weld2]] ||
                        weld2 == m->body_weldid[m->body_parentid[weld1]])) {
    return 1;
  }
  // Planes and height fields have no bounding sphere (rbound 0): MuJoCo's own tests decide.
  if (m->geom_rbound[g1] <= 0 || m->geom_rbound[g2] <= 0) return 0;
  const double margin =
      (mjENABLED(mjENBL_OVERRIDE) ? m->opt.o_margin
                                  : std::max(m->geom_margin[g1], m->geom_margin[g2])) +
      kSlack;
  // MuJoCo's bounding sphere test (it follows the filter), first because it is cheaper.
  const Eigen::Map<const Eigen::Vector3d> p1(d->geom_xpos + 3 * g1), p2(d->geom_xpos + 3 * g2);
  const double reach = m->geom_rbound[g1] + m->geom_rbound[g2] + margin;
  if ((p1 - p2).squaredNorm() > reach * reach) return 1;
  return FaceAxesSeparate(m, d, g1, g2, margin) ? 1 : 0;
}

void ThrowMujocoError(const char* message) {
  throw std::runtime_error(std::string("MuJoCo: ") + message);
}

void InstallMujocoCallbacks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mjcb_contactfilter = RejectGeomPair;
    mju_user_error = ThrowMujocoError;
    mju_user_warning = [](const char*) {};  // PhysicsState::Step turns the counts into errors
  });
}

}  // namespace placegrasp
