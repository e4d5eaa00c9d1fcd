#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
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

}  // namespace placegrasp::test

/// Skips the test, saying why, when the shared meshes are absent.
#define PLACEGRASP_REQUIRE_SHARED_DATA(dir)                                              \
  const std::string dir = ::placegrasp::test::SharedDataDir();                           \
  if (dir.empty()) {                                                                     \
    GTEST_SKIP() << "shared meshes not found: set PLACEGRASP_DATA or place shared/data " \
                    "beside the repository";                                             \
  }
