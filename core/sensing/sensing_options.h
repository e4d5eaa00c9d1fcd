#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/sensing/surface_reconstruction.h"
#include "core/sensing/tsdf_volume.h"
#include "core/util/enum_names.h"

namespace placegrasp {

/// How sensed environment entries (`points:` and `depth:`) become a field.
enum class SensedFieldMethod {
  kTsdf,     ///< TSDF fusion of the depth images, then the ESDF of the occupied voxels
  kPoisson,  ///< Poisson reconstruction of all points into a mesh, then its exact mesh SDF
};
inline constexpr EnumName<SensedFieldMethod> kSensedFieldMethodNames[] = {
    {SensedFieldMethod::kTsdf, "tsdf"}, {SensedFieldMethod::kPoisson, "poisson"}};
inline const char* ToString(SensedFieldMethod method) {
  return NameOf(kSensedFieldMethodNames, method);
}
/// @throws std::invalid_argument "unknown sensing method 'M'; use tsdf or poisson".
inline SensedFieldMethod SensedFieldMethodFromString(const std::string& name) {
  return ValueOf(kSensedFieldMethodNames, name, "sensing method");
}

/// The scene file's `sensing:` block.
struct SensingOptions {
  SensedFieldMethod method = SensedFieldMethod::kTsdf;
  /// TSDF region, voxel and truncation. An empty region means: the box of every back-projected
  /// point, grown by `region_padding`.
  TsdfOptions tsdf;
  double region_padding = 0.05;
  /// Never-observed voxels are occupied (the conservative default) or free.
  bool unobserved_occupied = true;
  PoissonOptions poisson;
  /// Progress bars on stderr over the fused views and the Poisson stages (set by the caller,
  /// not a scene key; LoadScene sets it and poisson.progress from its argument).
  bool progress = false;
};

/// What building a sensed body did.
struct SensingReport {
  SensedFieldMethod method = SensedFieldMethod::kTsdf;
  double seconds = 0;  ///< wall clock of the whole build
  // TSDF
  Eigen::AlignedBox3d region;
  size_t voxels = 0, occupied_voxels = 0, unobserved_voxels = 0;
  double truncation = 0;
  // Poisson
  PoissonReport poisson;
  size_t triangles = 0;
};

}  // namespace placegrasp
