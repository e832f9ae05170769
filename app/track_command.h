#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace footfall {

/// `footfall track sdat --pcap FILE [--calibration FILE] [--labels FILE]
/// [--pose X,Y,Z[,YAW_DEG]] [--config sdat.yaml] [--set key=value]... [--seed N]
/// [--rate HZ] --out DIR`: runs SDAT (Xiao et al. 2016; trackers/sdat,
/// docs/sdat.md) on a recorded Velodyne capture, without the simulator. The
/// capture is read with the HDL-32E's fixed table unless --calibration gives
/// a table (an HDL-64E's reads HDL-64E packets). Times are shifted so that
/// t_s = 0 is the whole second before the capture's first firing (Unix time
/// stays in DIR/sdat_run.yaml as capture_origin_unix_s). Writes, atomically:
///   DIR/tracks.csv          docs/formats.md "Tracks", at --rate (default 10 Hz);
///   DIR/tracklets.csv       SDAT's tracklets (WriteTrackletsCsv), for plotting;
///   DIR/moving_points.csv   t_s,x_m,y_m,z_m,laser of every return labelled moving;
///   DIR/point_labels.csv    moving_true,moving_predicted per labelled return,
///                           only with --labels (for `footfall score --points`);
///   DIR/sdat.yaml           the resolved configuration;
///   DIR/sdat_run.yaml       counts, stage timings and the time origin.
void AddTrackCommand(CLI::App& app);

struct TrackSdatOptions {
  std::string pcap;
  std::string calibration;
  std::string labels;
  std::string pose;
  std::string config;
  std::vector<std::string> overrides;
  std::uint64_t seed{0};
  double rate_hz{10.0};
  std::string out;
};

/// What `footfall track sdat` does, for tests: returns the number of tracks.
/// @throws InputError for bad files, flags and configuration values.
int RunTrackSdat(const TrackSdatOptions& options);

}  // namespace footfall
