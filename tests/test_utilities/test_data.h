#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>

namespace placegrasp::test {

/// The shared real meshes: $PLACEGRASP_DATA, else ../shared/data beside the source tree.
/// Empty when neither holds a meshes/ folder.
inline std::string SharedDataDir() {
  const char* env = std::getenv("PLACEGRASP_DATA");
  const std::string dir = env && *env ? env : PLACEGRASP_DEFAULT_DATA_DIR;
  std::error_code ec;
  return std::filesystem::is_directory(std::filesystem::path(dir) / "meshes", ec) ? dir : "";
}

/// A fresh folder under the system temp dir, removed when the object goes.
class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    path_ = std::filesystem::temp_directory_path() /
            ("placegrasp_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter_++));
    std::filesystem::create_directories(path_);
  }
  ~TemporaryDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  static inline int counter_ = 0;
  std::filesystem::path path_;
};

/// The text of the real-mesh config (experiments/configs/ycb_mug_ndf_rack.yaml, the YCB mug on
/// the NDF rack) with its mesh paths, written relative to the config as ../shared/data beside
/// the repository, pointed at `data`, the shared data folder.
inline std::string RealMeshConfigText(const std::string& data) {
  std::ifstream in(std::string(PLACEGRASP_SOURCE_DIR) +
                   "/experiments/configs/ycb_mug_ndf_rack.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return std::regex_replace(text, std::regex("\\.\\./\\.\\./\\.\\./shared/data"), data);
}

/// RealMeshConfigText(data) written into `dir`: its path.
inline std::string RealMeshConfigFile(const std::string& data, const TemporaryDirectory& dir) {
  const std::string path = dir.File("ycb_mug_ndf_rack.yaml");
  std::ofstream(path) << RealMeshConfigText(data);
  return path;
}

}  // namespace placegrasp::test

/// Skips the test, saying why, when the shared meshes are absent.
#define PLACEGRASP_REQUIRE_SHARED_DATA(dir)                                              \
  const std::string dir = ::placegrasp::test::SharedDataDir();                           \
  if (dir.empty()) {                                                                     \
    GTEST_SKIP() << "shared meshes not found: set PLACEGRASP_DATA or place shared/data " \
                    "beside the repository";                                             \
  }
