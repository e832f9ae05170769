// footfall sweep as a user runs it: killed halfway and started again, failing
// runs, summary and plots.
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "tests/run_footfall.h"
#include "tests/temp_dir_test.h"

namespace footfall {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class SweepCliTest : public TempDirTest {
 protected:
  static int CountRuns(const fs::path& runs) {
    int n = 0;
    std::error_code error;
    for (const auto& e : fs::directory_iterator(runs, error)) {
      n += e.path().filename().string().starts_with("r");
    }
    return n;
  }
  static std::vector<std::string> Lines(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

TEST_F(SweepCliTest, KilledHalfwayResumesDoingEveryRunOnce) {
  const fs::path out = root_ / "sweep";
  const std::string bin = FootfallBinary();
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string log = (root_ / "first.log").string();
    std::freopen(log.c_str(), "w", stdout);
    std::freopen(log.c_str(), "a", stderr);
    ::execl(bin.c_str(), bin.c_str(), "sweep", "tests/data/sweeps/crossing.yaml", "--out",
            out.c_str(), "-j", "2", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Kill it the hard way once a quarter of the 81 runs are done.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (CountRuns(out / "runs") < 20 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  // Its runs die with it (PR_SET_PDEATHSIG); give them a moment to go.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  std::map<std::string, ino_t> finished;
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    const std::string name = e.path().filename().string();
    struct stat st {};
    if (name.starts_with("r") && ::stat(e.path().c_str(), &st) == 0) finished[name] = st.st_ino;
  }
  ASSERT_GE(finished.size(), 20u);
  ASSERT_LT(finished.size(), 81u) << "the sweep ended before it could be killed";

  const FootfallResult again =
      RunFootfall("sweep tests/data/sweeps/crossing.yaml --out " + out.string() + " -j 2");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_THAT(again.output,
              HasSubstr(std::to_string(finished.size()) + " done already, " +
                        std::to_string(81 - finished.size()) + " to run"));
  EXPECT_THAT(again.output, HasSubstr("81 runs: 81 done, 0 failed, 0 pending"));
  // The runs finished before the kill are the same folders: not redone.
  for (const auto& [name, inode] : finished) {
    struct stat st {};
    ASSERT_EQ(::stat((out / "runs" / name).c_str(), &st), 0);
    EXPECT_EQ(st.st_ino, inode) << name << " was run again";
  }
  EXPECT_EQ(CountRuns(out / "runs"), 81);
  for (const auto& e : fs::directory_iterator(out / "runs")) {
    EXPECT_FALSE(e.path().filename().string().starts_with(".")) << "left over: " << e.path();
  }
  const std::vector<std::string> table = Lines(out / "results.csv");
  ASSERT_EQ(table.size(), 82u);
  EXPECT_EQ(table[0],
            "run,status,seed,tracker.foot_gate_m,tracker.max_coast_s,"
            "sensors.0.range_noise_sigma_m,mota,id_switches,idf1,fragmentations,wall_s,"
            "realtime_factor,error");
  for (std::size_t i = 1; i < table.size(); ++i) EXPECT_THAT(table[i], HasSubstr(",done,"));

  const FootfallResult summary = RunFootfall("sweep summary " + out.string());
  ASSERT_EQ(summary.exit_code, 0) << summary.output;
  EXPECT_THAT(summary.output, HasSubstr("mean [95% interval over seeds] per setting"));
  EXPECT_EQ(Lines(out / "summary.csv").size(), 28u);  // 27 settings
  int plots = 0;
  for (const auto& e : fs::directory_iterator(out / "plots")) plots += e.path().extension() == ".png";
  EXPECT_EQ(plots, 12);  // 4 metrics x 3 parameters
}

TEST_F(SweepCliTest, AFailingRunIsRecordedAndTheSweepGoesOn) {
  // A departure beyond the end of its edge is found only when SUMO loads the
  // network, i.e. when the run starts: check cannot catch it.
  const fs::path file = root_ / "failing.yaml";
  std::ofstream(file) << "scenario: " << fs::absolute("scenarios/ci_close_crossing/scenario.yaml").string()
                      << "\nset: [tracker.type=cui_laser, duration_s=5]\n"
                      << "parameters:\n  - {key: crowd.persons.0.depart_pos_m, values: [0, 500]}\n";
  const fs::path out = root_ / "out";
  FootfallResult r = RunFootfall("sweep check " + file.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  r = RunFootfall("sweep " + file.string() + " --out " + out.string() + " -j 2");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("2 runs: 1 done, 1 failed, 0 pending"));
  EXPECT_THAT(r.output, HasSubstr("run r0002 failed: "));
  EXPECT_THAT(r.output, HasSubstr("500 is beyond the end of edge"));
  EXPECT_TRUE(fs::is_directory(out / "runs" / "r0001"));
  EXPECT_FALSE(fs::exists(out / "runs" / "r0002"));
  const std::vector<std::string> table = Lines(out / "results.csv");
  ASSERT_EQ(table.size(), 3u);
  EXPECT_THAT(table[2], HasSubstr("r0002,failed,1,500,,,,,,,"));
  EXPECT_THAT(table[2], HasSubstr("beyond the end of edge"));
}

TEST_F(SweepCliTest, CheckNamesTheBadValue) {
  const FootfallResult r = RunFootfall("sweep check tests/data/sweeps/bad_value.yaml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad_value.yaml:6:24: parameters.0.values.2: run r0003: "
                                  "--set tracker.foot_gate_m=-1"));
  const FootfallResult ok = RunFootfall("sweep check tests/data/sweeps/crossing.yaml");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_THAT(ok.output, HasSubstr("ok: 81 runs"));
}

TEST_F(SweepCliTest, RegressFailsWithATableWhenATrackerParameterIsWorsened) {
  // A foot gate of 10 cm loses the feet between scans (the case's default is 30).
  const FootfallResult r = RunFootfall("regress --only crossing --out " + (root_ / "r").string() +
                                       " --set tracker.foot_gate_m=0.1");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_THAT(r.output, HasSubstr("crossing/cui_laser          mota"));
  EXPECT_THAT(r.output, HasSubstr("WORSE"));
  EXPECT_THAT(r.output, HasSubstr("got WORSE than scenarios/regression/expected.yaml allows"));
}

}  // namespace
}  // namespace footfall
