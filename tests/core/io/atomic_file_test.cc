#include "core/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/util/host_name.h"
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

// Ctrl-C in the middle of writing an output, in a child process: it ends by the signal, and
// neither the output, nor its temporary, nor the one written before it is left.
TEST(OutputFiles, AnInterruptLeavesNoTemporaries) {
  test::TemporaryDirectory dir;
  std::ofstream(dir.File("kept.txt")) << "old";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    RemoveTemporariesOnSignals();
    OutputFiles outputs;
    outputs.AddText(dir.File("kept.txt"), "new");
    outputs.Add(dir.File("big.txt"), [](const std::string& temporary) {
      std::ofstream out(temporary);
      out << std::string(1 << 20, 'x') << std::flush;
      std::raise(SIGINT);
    });
    outputs.Commit();
    _exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << status;
  EXPECT_EQ(WTERMSIG(status), SIGINT);
  EXPECT_EQ(Read(dir.File("kept.txt")), "old");
  std::vector<std::string> entries;
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    entries.push_back(entry.path().filename().string());
  }
  EXPECT_EQ(entries, std::vector<std::string>{"kept.txt"});
}

TEST(OutputFiles, RemovePendingTemporariesLeavesCommittedFiles) {
  test::TemporaryDirectory dir;
  OutputFiles committed;
  committed.AddText(dir.File("a.txt"), "alpha");
  committed.Commit();
  OutputFiles pending;
  pending.AddText(dir.File("b.txt"), "beta");
  const std::string temporary =
      dir.File("b.txt") + ".tmp." + HostName() + "." + std::to_string(::getpid());
  ASSERT_TRUE(std::filesystem::exists(temporary));
  RemovePendingTemporaries();
  EXPECT_FALSE(std::filesystem::exists(temporary));
  EXPECT_EQ(Read(dir.File("a.txt")), "alpha");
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

TEST(OutputFiles, RefusesAPathTwiceAndATargetThatIsNoFile) {
  const test::TemporaryDirectory dir;
  OutputFiles outputs;
  outputs.AddText(dir.File("a.json"), "{}");
  EXPECT_THROW(outputs.AddText(dir.path().string() + "/./a.json", "{}"), std::invalid_argument);
  EXPECT_THROW(outputs.AddText(dir.path().string(), "{}"), std::invalid_argument);
  EXPECT_THROW(outputs.AddText(dir.File("missing/a.json"), "{}"), std::invalid_argument);
  outputs.Commit();
  EXPECT_TRUE(std::filesystem::is_directory(dir.path()));
}

TEST(CheckOutputPaths, RefusesReplacingAnInputOrAnotherOutput) {
  const test::TemporaryDirectory dir;
  const std::string input = dir.File("scene.yaml");
  std::ofstream(input) << "x";
  EXPECT_NO_THROW(CheckOutputPaths({input, ""}, {dir.File("r.json"), ""}));
  EXPECT_THROW(CheckOutputPaths({input}, {dir.path().string() + "/../" +
                                          dir.path().filename().string() + "/scene.yaml"}),
               std::invalid_argument);
  EXPECT_THROW(CheckOutputPaths({input}, {dir.File("r.json"), dir.File("r.json")}),
               std::invalid_argument);
  try {
    CheckOutputPaths({}, {dir.File("none/r.json")});
    FAIL() << "a missing folder was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CheckOutputFolder(input, "--out"), std::invalid_argument);
  EXPECT_NO_THROW(CheckOutputFolder(dir.File("new_folder"), "--out"));
}

}  // namespace
}  // namespace placegrasp
