#include "app/track_command.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/output_dir.h"
#include "app/pose_option.h"
#include "app/track_command_cui.h"
#include "base/archive.h"
#include "base/input_error.h"
#include "metrics/point_labels.h"
#include "sensors/io/velodyne_calibration_io.h"
#include "sensors/io/velodyne_pcap.h"
#include "trackers/sdat/detection_labels.h"
#include "trackers/sdat/sdat_tracker.h"
#include "trackers/tracks.h"

namespace footfall {
namespace {

void Write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
  if (!out) throw InputError(file.string() + ": cannot be written");
}

}  // namespace

int RunTrackSdat(const TrackSdatOptions& o) {
  if (o.pcap.empty()) throw InputError("track sdat: --pcap FILE is required");
  if (o.out.empty()) throw InputError("track sdat: --out DIR is required");
  if (!(o.rate_hz > 0.0) || !std::isfinite(o.rate_hz)) {
    throw InputError("--rate: " + std::to_string(o.rate_hz) + " is out of range; expected > 0");
  }
  SdatConfig config;
  Archive archive = o.config.empty()
                        ? Archive::ForReadingText("{}", "--set", std::filesystem::current_path(),
                                                  o.overrides)
                        : Archive::ForReading(o.config, o.overrides);
  archive.ReadRoot(&config);

  const VelodyneCalibration calibration = o.calibration.empty()
                                              ? VelodyneCalibration::Hdl32e()
                                              : ReadVelodyneCalibration(o.calibration);
  OutputDir out(o.out);
  std::ofstream moving(out.staging() / "moving_points.csv");
  moving << "t_s,x_m,y_m,z_m,laser\n" << std::fixed;
  std::vector<PointLabel> point_labels;  // only with --labels, for scoring
  SdatTracker tracker(config, o.seed, [&](const LabelledSweep& l) {
    for (std::size_t i = 0; i < l.sweep.returns.size(); ++i) {
      if (!l.moving[i]) continue;
      const LaserReturn& r = l.sweep.returns[i];
      moving << std::setprecision(6) << r.t_s << ',' << std::setprecision(4) << r.p_W.x() << ','
             << r.p_W.y() << ',' << r.p_W.z() << ',' << r.beam << '\n';
    }
    if (!o.labels.empty()) AppendPointLabels(l, &point_labels);
  });
  // Sweeps go to the tracker as the reader completes them: a capture is far
  // larger in memory than on disk (8 GB of returns a minute of HDL-64E), and
  // the tracker keeps only the sweeps its windows still need. wall_s counts
  // the tracker alone, not the reading.
  std::optional<double> origin_s;
  double first_s = 0.0, duration_s = 0.0, wall_s = 0.0;
  ReadVelodynePcap(o.pcap, calibration,
                   {.labels_file = o.labels, .sensor_id = 0, .X_WS = ParsePoseOption("--pose", o.pose)},
                   [&](LaserSweep&& s) {
                     // The tracks format counts frames from t = 0: shift Unix
                     // time to the capture's first whole second (an offset
                     // exact in double).
                     const bool first = !origin_s;
                     if (first) origin_s = std::floor(s.t_start_s);
                     s.t_start_s -= *origin_s;
                     s.t_end_s -= *origin_s;
                     for (LaserReturn& r : s.returns) r.t_s -= *origin_s;
                     if (first) first_s = s.t_start_s;
                     duration_s = s.t_end_s;
                     const auto start = std::chrono::steady_clock::now();
                     tracker.AddSweep(s);
                     wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                             start).count();
                   });
  if (!origin_s) throw InputError(o.pcap + ": the capture holds no Velodyne data packets");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Track> tracks = tracker.Finish();
  wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  moving.close();
  if (!moving) throw InputError(o.out + ": cannot write moving_points.csv");

  {
    std::ostringstream csv;
    WriteTracksCsv(csv, tracks, o.rate_hz, duration_s);
    Write(out.staging() / "tracks.csv", csv.str());
    std::ostringstream tracklets;
    WriteTrackletsCsv(tracklets, tracker.tracklets());
    Write(out.staging() / "tracklets.csv", tracklets.str());
    Write(out.staging() / "sdat.yaml", Archive::ForWriting().WriteRoot(config));
  }
  std::optional<PointLabelResult> points;
  if (!o.labels.empty()) {
    std::ostringstream csv;
    csv << "moving_true,moving_predicted\n";
    for (const PointLabel& p : point_labels) {
      csv << int{p.moving_true} << ',' << int{p.moving_predicted} << '\n';
    }
    Write(out.staging() / "point_labels.csv", csv.str());
    points = ScorePointLabels(point_labels);
  }
  const SdatStats& st = tracker.stats();
  std::ostringstream run;
  run << std::setprecision(15) << "capture_origin_unix_s: " << *origin_s << "\n"
      << std::setprecision(6) << "duration_s: " << duration_s << "\nsweeps: " << st.sweeps
      << "\nreturns: " << st.returns << "\nmoving_points: " << st.moving_points
      << "\nwindows: " << st.windows << "\ntracklets: " << st.tracklets
      << "\ntracks: " << tracks.size() << "\nthreads: " << tracker.num_threads()
      << "\nwall_s: " << wall_s
      << "\ndetection_s: " << st.detection_s << "\nransac_s: " << st.ransac_s
      << "\nassociation_s: " << st.association_s << "\n";
  Write(out.staging() / "sdat_run.yaml", run.str());
  out.Commit();

  std::cout << "track sdat: " << st.sweeps << " sweeps (" << st.returns << " returns) over "
            << duration_s - first_s << " s; " << config.detector << ": "
            << st.moving_points << " moving points; " << st.windows << " windows, "
            << st.tracklets << " tracklets, " << tracks.size() << " tracks in " << wall_s
            << " s -> " << o.out << "\n";
  if (points) {
    std::cout << "  moving points vs labels: R " << points->recall << ", P " << points->precision
              << ", F1 " << points->f1 << " (" << points->num_points << " returns)\n";
  }
  return static_cast<int>(tracks.size());
}

void AddTrackCommand(CLI::App& app) {
  CLI::App* track = app.add_subcommand(
      "track", "Run a tracker on a recorded capture, without the simulator.");
  track->require_subcommand(1);
  AddTrackCuiCommand(*track);
  auto o = std::make_shared<TrackSdatOptions>();
  CLI::App* sdat = track->add_subcommand(
      "sdat",
      "SDAT (Xiao et al. 2016, docs/sdat.md) on a Velodyne pcap: moving points, tracklets,\n"
      "tracks. Writes tracks.csv, tracklets.csv, moving_points.csv, sdat.yaml, sdat_run.yaml.");
  sdat->add_option("--pcap", o->pcap, "Velodyne capture (libpcap file)")->required();
  sdat->add_option("--calibration", o->calibration,
                   "Calibration table (db.xml or ROS YAML; default: HDL-32E fixed table)");
  sdat->add_option("--labels", o->labels,
                   "Label side file written with a simulated capture: scores the moving points");
  sdat->add_option("--pose", o->pose, "Sensor pose in the world: X,Y,Z[,YAW_DEG] (default 0,0,0)");
  sdat->add_option("--config", o->config, "YAML with SdatConfig keys (docs/sdat.md)");
  sdat->add_option("--set", o->overrides, "override a configuration key: key=value");
  sdat->add_option("--seed", o->seed, "RANSAC seed (default 0)");
  sdat->add_option("--rate", o->rate_hz, "tracks.csv frame rate in Hz (default 10)");
  sdat->add_option("--out", o->out, "output folder (created or replaced)")->required();
  sdat->callback([o] { RunTrackSdat(*o); });
}

}  // namespace footfall
