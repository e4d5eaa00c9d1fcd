#include "core/atomic_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "test_utilities/test_data.h"

namespace placegrasp {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(OutputFiles, FilesAppearOnlyOnCommit) {
  test::TemporaryDirectory dir;
  {
    OutputFiles outputs;
    outputs.AddText(dir.File("a.txt"), "alpha");
    outputs.AddText(dir.File("b.txt"), "beta");
    EXPECT_FALSE(std::filesystem::exists(dir.File("a.txt")));
    outputs.Commit();
  }
  EXPECT_EQ(Read(dir.File("a.txt")), "alpha");
  EXPECT_EQ(Read(dir.File("b.txt")), "beta");
}

TEST(OutputFiles, AFailureLeavesNeitherTargetsNorTemporaries) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("a.txt")) << "old";
  try {
    OutputFiles outputs;
    outputs.AddText(dir.File("a.txt"), "new");
    outputs.Add(dir.File("b.txt"), [](const std::string&) { throw std::runtime_error("boom"); });
    outputs.Commit();
    FAIL();
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(Read(dir.File("a.txt")), "old");  // untouched
  EXPECT_FALSE(std::filesystem::exists(dir.File("b.txt")));
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "a.txt");
  }
  EXPECT_EQ(entries, 1);
}

TEST(WriteTextFile, NamesTheFileItCannotWrite) {
  test::TemporaryDirectory dir;
  try {
    WriteTextFile(dir.File("missing/x.txt"), "x");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '" + dir.File("missing/x.txt") + "'"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace placegrasp
