// The pcap path gives the tracks of the in-memory path: simulated HDL-64E
// sweeps fed to SdatTracker directly, and the same sweeps written as a
// Velodyne capture (VelodynePcapWriter, as `footfall run` records
// hdl_NAME.pcap), read back through the calibration table (ReadVelodynePcap,
// as `footfall track sdat` reads it) and fed to another SdatTracker.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <gtest/gtest.h>

#include "sdat_plaza_scene.h"
#include "sensors/io/velodyne_calibration_io.h"
#include "sensors/io/velodyne_pcap.h"
#include "tests/temp_dir_test.h"
#include "trackers/sdat/sdat_tracker.h"

namespace footfall {
namespace {

struct Tracked {
  std::vector<Track> tracks;
  SdatStats stats;
};

Tracked RunSdat(const std::vector<LaserSweep>& sweeps) {
  SdatTracker tracker(SdatConfig{}, 5);
  for (const LaserSweep& s : sweeps) tracker.AddSweep(s);
  Tracked out;
  out.tracks = tracker.Finish();
  out.stats = tracker.stats();
  return out;
}

class SdatPcapScenarioTest : public TempDirTest {};

// What the packet format changes, and so the tolerances:
// - range: 2 mm units, but the simulator already rounds to them, so points
//   agree to double rounding (tests/sensors/laser_pcap_test.cc: 1e-9 m);
// - rotation: 0.01 degree, the simulator's own azimuths (equal there);
// - time: a packet holds whole microseconds, so every firing time moves by
//   under 1 us. Track samples are control points at window boundaries
//   t_0 + c * window_s, t_0 the first firing: they move by under 1 us too.
//   A control point is a point of a fitted (x, y, t) line, so it moves by the
//   speed times the time shift, under max_speed_mps * 1 us = 3 um (plus the
//   points' own 1e-9 m). Tolerance 1e-5 m.
// Labels (moving or static) and the points' windows could only change for a
// time gap or a window boundary within 1 us of a firing; the moving-point
// counts are compared exactly, so such a case would show.
// The writer drops a short last packet (a real sensor sends whole packets):
// the in-memory sweeps are cut the same way, at the last whole packet.
TEST_F(SdatPcapScenarioTest, PcapPathGivesTheInMemoryTracks) {
  testing::SimulatedPlaza sim = testing::SimulatePlaza(14.0, 5.0);
  const auto pcap = root_ / "hdl.pcap", labels = root_ / "hdl.labels", yaml = root_ / "hdl.yaml";
  std::int64_t columns_written = 0;
  {
    VelodynePcapWriter writer(pcap, labels, sim.calibration);
    for (const LaserSweep& s : sim.sweeps) writer.Write(s);
    writer.Commit();
    columns_written = writer.packets() * 6;  // 6 HDL-64E columns a packet
  }
  WriteVelodyneCalibrationYaml(sim.calibration, yaml);
  const std::vector<LaserSweep> read =
      ReadVelodynePcap(pcap, ReadVelodyneCalibration(yaml),
                       {.labels_file = labels, .sensor_id = 0, .X_WS = sim.X_WS});

  std::int64_t columns = 0;
  for (LaserSweep& s : sim.sweeps) {
    const std::int64_t keep = std::clamp<std::int64_t>(columns_written - columns, 0, s.num_columns());
    columns += s.num_columns();
    s.returns.resize(static_cast<std::size_t>(keep) * s.num_lasers);
  }
  while (!sim.sweeps.empty() && sim.sweeps.back().returns.empty()) sim.sweeps.pop_back();
  ASSERT_EQ(read.size(), sim.sweeps.size());

  const Tracked memory = RunSdat(sim.sweeps), file = RunSdat(read);
  std::printf("%zu sweeps, %lld returns, %lld moving; %zu tracks in memory, %zu from the pcap\n",
              read.size(), static_cast<long long>(file.stats.returns),
              static_cast<long long>(file.stats.moving_points), memory.tracks.size(),
              file.tracks.size());
  EXPECT_EQ(memory.stats.returns, file.stats.returns);
  EXPECT_EQ(memory.stats.moving_points, file.stats.moving_points);
  EXPECT_EQ(memory.stats.tracklets, file.stats.tracklets);
  ASSERT_GE(memory.tracks.size(), 2u);  // people crossing: not a vacuous comparison
  ASSERT_EQ(memory.tracks.size(), file.tracks.size());
  double largest_m = 0.0;
  for (std::size_t i = 0; i < memory.tracks.size(); ++i) {
    const Track& a = memory.tracks[i];
    const Track& b = file.tracks[i];
    EXPECT_EQ(a.id, b.id);
    ASSERT_EQ(a.samples.size(), b.samples.size()) << "track " << a.id;
    for (std::size_t j = 0; j < a.samples.size(); ++j) {
      EXPECT_NEAR(a.samples[j].t_s, b.samples[j].t_s, 1e-6);
      const double d_m = (a.samples[j].p_W - b.samples[j].p_W).norm();
      EXPECT_LT(d_m, 1e-5) << "track " << a.id << " sample " << j;
      largest_m = std::max(largest_m, d_m);
    }
  }
  std::printf("largest control-point difference %.3g m\n", largest_m);
}

}  // namespace
}  // namespace footfall
