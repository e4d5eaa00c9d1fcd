#include "core/util/input_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace placegrasp {
namespace {

TEST(RequireRegularFile, AcceptsAFileAndNamesWhatIsMissing) {
  const std::filesystem::path dir = testing::TempDir();
  const std::string file = (dir / "input_file_test.txt").string();
  std::ofstream(file) << "x";
  EXPECT_NO_THROW(RequireRegularFile(file, "mesh file"));
  try {
    RequireRegularFile((dir / "no_such_file.obj").string(), "mesh file");
    FAIL() << "a missing file was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mesh file '"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist or is not a file"), std::string::npos);
  }
  EXPECT_THROW(RequireRegularFile(dir.string(), "point cloud"), std::invalid_argument);
}

TEST(LowerCase, LowersAsciiLettersOnly) {
  EXPECT_EQ(LowerCase("EndSolid 3D_Part"), "endsolid 3d_part");
  EXPECT_EQ(LowerCase("\xC3\x89"), "\xC3\x89");  // a UTF-8 É stays as it is
}

TEST(LowerCaseExtension, KeepsTheDotAndLowersTheCase) {
  EXPECT_EQ(LowerCaseExtension("scans/cloud.PLY"), ".ply");
  EXPECT_EQ(LowerCaseExtension("depth.Png"), ".png");
  EXPECT_EQ(LowerCaseExtension("no_extension"), "");
}

}  // namespace
}  // namespace placegrasp
