#pragma once

// The fuzz targets' bodies, shared by the libFuzzer executables (one per parser) and by the
// replay of their regression inputs in every build (tests/core/fuzz_regressions_test.cc).
// The input is written to a file that the parser reads, since the parsers take paths as the
// command line gives them. A parser may refuse its input only with std::invalid_argument, the
// one-sentence error: anything else escaping (another exception, a crash, a sanitizer report,
// a hang) is a bug.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "core/geometry/mesh_io.h"
#include "core/geometry/mesh_report.h"
#include "core/grasps/grasp_importers.h"
#include "core/io/npy_array.h"
#include "core/scene/scene.h"

namespace placegrasp::fuzz {

/// Writes the input to a per-process file ending in `extension` and runs `parse(path)`.
template <typename Parse>
int RunOnInput(const std::uint8_t* data, size_t size, const std::string& extension, Parse parse) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("placegrasp_fuzz_" + std::to_string(::getpid()) + extension))
                               .string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    parse(path);
  } catch (const std::invalid_argument&) {
    // the documented refusal
  }
  std::remove(path.c_str());
  return 0;
}

/// Scene files (YAML): the whole loader with its validation.
inline int FuzzScene(const std::uint8_t* data, size_t size) {
  return RunOnInput(data, size, ".yaml", [](const std::string& path) { LoadScene(path); });
}

/// Grasps files in JSON (ours and Contact-GraspNet's), through the importer that picks the
/// format by contents.
inline int FuzzGraspsJson(const std::uint8_t* data, size_t size) {
  return RunOnInput(data, size, ".json", [](const std::string& path) {
    ImportGrasps(path, Eigen::Isometry3d::Identity(), GripperGeometry{});
  });
}

/// Grasps files in CSV (one grasp per row: pose, width, quality).
inline int FuzzGraspsCsv(const std::uint8_t* data, size_t size) {
  return RunOnInput(data, size, ".csv", [](const std::string& path) {
    ImportGrasps(path, Eigen::Isometry3d::Identity(), GripperGeometry{});
  });
}

/// .npy arrays, and the grasp importers that read them (graspnetAPI N x 17, Contact-GraspNet
/// N x 18).
inline int FuzzGraspsNpy(const std::uint8_t* data, size_t size) {
  return RunOnInput(data, size, ".npy", [](const std::string& path) {
    try {
      ReadNpy(path);
    } catch (const std::invalid_argument&) {
    }
    ImportGrasps(path, Eigen::Isometry3d::Identity(), GripperGeometry{});
  });
}

/// Mesh files through assimp (the first byte picks OBJ, PLY, STL or OFF), then the report and
/// the plausibility check every mesh of a scene passes.
inline int FuzzMesh(const std::uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".obj", ".ply", ".stl", ".off"};
  return RunOnInput(data + 1, size - 1, kExtensions[data[0] % 4], [](const std::string& path) {
    CheckMeshPlausible(AnalyseMesh(LoadMesh(path)), MeshRole::kObject, "the fuzzed mesh");
  });
}

}  // namespace placegrasp::fuzz
