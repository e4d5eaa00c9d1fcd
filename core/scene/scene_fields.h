#pragma once

// The positive-length keys of the scene file's mug, gripper and sdf sections, shared by the
// reader and the writer so that a new field is added in one place.
#include "core/io/yaml_reader.h"
#include "core/scene/scene.h"

namespace placegrasp {

inline const LengthFields<MugParameters> kMugFields = {
    {"radius", &MugParameters::radius},
    {"height", &MugParameters::height},
    {"wall", &MugParameters::wall},
    {"bottom", &MugParameters::bottom},
    {"handle_radius", &MugParameters::handle_radius},
    {"handle_thickness", &MugParameters::handle_thickness},
    {"handle_height", &MugParameters::handle_height}};
inline const LengthFields<GripperGeometry> kGripperFields = {
    {"finger_length", &GripperGeometry::finger_length},
    {"finger_width", &GripperGeometry::finger_width},
    {"finger_thickness", &GripperGeometry::finger_thickness},
    {"max_opening", &GripperGeometry::max_opening}};
inline const LengthFields<SdfOptions> kSdfFields = {{"voxel", &SdfOptions::voxel},
                                                    {"padding", &SdfOptions::padding},
                                                    {"sample_spacing", &SdfOptions::sample_spacing},
                                                    {"max_memory_mb", &SdfOptions::max_memory_mb}};

}  // namespace placegrasp
