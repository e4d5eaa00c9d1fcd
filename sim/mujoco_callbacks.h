#pragma once

struct mjModel_;
struct mjData_;

namespace placegrasp {

/// Process-wide callbacks of MuJoCo that every model of ours relies on.
///
/// MuJoCo 2.2's only test before a geom pair's narrow phase is their bounding spheres, and a
/// peg's or a table's sphere is as large as the peg or the table: every piece of a mug hanging
/// on a peg or standing on a table passed it, and each such pair cost a box-box or a libccd
/// call a step (more than half of a trial's time). This filter adds a test of the geoms'
/// oriented bounding boxes (separated along one of the six face axes of the two boxes), which
/// rejects only pairs that cannot touch, so the contacts are exactly MuJoCo's.
///
/// It is installed as mjcb_contactfilter, which replaces MuJoCo's built-in filter, so it first
/// applies the same rules (contype/conaffinity, bodies welded together, a body and its parent).
/// The callback is process-wide; every model of ours uses it. Boxes, spheres, capsules and
/// cylinders get the box test (all our models hold); planes and height fields are left to
/// MuJoCo's own tests.
int RejectGeomPair(const mjModel_* m, mjData_* d, int geom1, int geom2);

/// MuJoCo reports a fatal error (e.g. its stack is full) through mju_user_error and, without
/// one, ends the process. Ours throws std::runtime_error with MuJoCo's message instead, so a
/// trial fails with a sentence; the mjData it ran on must be reset before its next use
/// (PhysicsState::Reset does).
[[noreturn]] void ThrowMujocoError(const char* message);

/// Installs RejectGeomPair and ThrowMujocoError, and silences MuJoCo's printed warnings (the
/// ones that matter become errors in PhysicsState::Step) (idempotent, thread-safe).
void InstallMujocoCallbacks();

}  // namespace placegrasp
