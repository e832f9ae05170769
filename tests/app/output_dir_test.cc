#include "app/output_dir.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/temp_dir_test.h"

namespace footfall {
namespace {

namespace fs = std::filesystem;

class OutputDirTest : public TempDirTest {
 protected:
  static void Write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
  static std::string Read(const fs::path& p) {
    std::stringstream s;
    s << std::ifstream(p).rdbuf();
    return s.str();
  }
};

TEST_F(OutputDirTest, AppearsOnlyOnCommit) {
  const fs::path target = root_ / "run";
  OutputDir out(target);
  Write(out.staging() / "gt.csv", "a\n");
  EXPECT_FALSE(fs::exists(target));
  out.Commit();
  EXPECT_EQ(Read(target / "gt.csv"), "a\n");
  EXPECT_FALSE(fs::exists(out.staging()));
}

TEST_F(OutputDirTest, FailedRunKeepsThePreviousResultAndLeavesNoDebris) {
  const fs::path target = root_ / "run";
  {
    OutputDir first(target);
    Write(first.staging() / "gt.csv", "first\n");
    first.Commit();
  }
  {
    OutputDir second(target);
    Write(second.staging() / "gt.csv", "half");
  }  // no Commit: as when a run throws
  EXPECT_EQ(Read(target / "gt.csv"), "first\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1);
}

TEST_F(OutputDirTest, CommitReplacesTheWholeOldFolder) {
  const fs::path target = root_ / "run";
  {
    OutputDir first(target);
    Write(first.staging() / "stale.csv", "x\n");
    first.Commit();
  }
  OutputDir second(target);
  Write(second.staging() / "gt.csv", "new\n");
  second.Commit();
  EXPECT_FALSE(fs::exists(target / "stale.csv"));  // no mix of two runs
  EXPECT_EQ(Read(target / "gt.csv"), "new\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(root_), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace footfall
