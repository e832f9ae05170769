#include "app/run_tracker.h"

#include <algorithm>
#include <vector>

#include "app/placed_scanners_yaml.h"
#include "base/atomic_file.h"
#include "base/random.h"
#include "render/camera_config.h"
#include "trackers/cui/cui_fusion_tracker.h"
#include "trackers/cui/cui_laser_tracker.h"
#include "trackers/sdat/sdat_tracker.h"
#include "trackers/tracks.h"

namespace footfall {

RunTracker::RunTracker(const Scenario& scenario) {
  for (int i : TrackerInputs(scenario)) inputs_.insert(scenario.sensors[i].name);
  if (scenario.tracker.type == "sdat") {
    sdat_ = std::make_unique<SdatTracker>(scenario.tracker.sdat,
                                          DeriveRng(scenario.seed, "tracker/sdat")());
  } else if (scenario.tracker.type == "cui_laser") {
    cui_ = std::make_unique<CuiLaserTracker>(scenario.tracker.cui_laser);
  } else if (scenario.tracker.type == "cui_fusion" || scenario.tracker.type == "cui_vision") {
    const CuiFusionSources sources = scenario.tracker.type == "cui_fusion"
                                         ? CuiFusionSources::kLaserAndVision
                                         : CuiFusionSources::kVisionOnly;
    // TrackerInputs gives it exactly one camera.
    for (int i : TrackerInputs(scenario)) {
      const SensorSpec& spec = scenario.sensors[i];
      if (spec.type != "camera") continue;
      fusion_ = std::make_unique<CuiFusionTracker>(
          scenario.tracker.cui_laser, scenario.tracker.cui_fusion,
          MakeCameraCalibration(spec.camera, spec.pose.ToIsometry()), sources);
    }
  }
}

RunTracker::~RunTracker() = default;

void RunTracker::Feed(const LaserOutput& out) {
  if (sdat_) {
    for (const LaserSweep& sweep : out.sweeps) {
      if (inputs_.contains(sweep.sensor_name)) sdat_->AddSweep(sweep);
    }
  }
  if (cui_ || fusion_) {
    // Several scanners interleaved in time, as the trackers want them.
    std::vector<const LaserScan*> scans;
    for (const LaserScan& scan : out.scans) {
      if (inputs_.contains(scan.sensor_name)) scans.push_back(&scan);
    }
    std::stable_sort(scans.begin(), scans.end(),
                     [](const LaserScan* a, const LaserScan* b) { return a->t_end_s < b->t_end_s; });
    for (const LaserScan* scan : scans) {
      if (cui_) cui_->AddScan(*scan);
      if (fusion_) fusion_->AddScan(*scan);
    }
  }
}

void RunTracker::FeedImage(const std::string& camera, const CameraImage& image) {
  if (fusion_ && inputs_.contains(camera)) fusion_->AddImage(image);
}

int RunTracker::Finish(const Scenario& scenario, const std::filesystem::path& dir) {
  const std::vector<Track> tracks = sdat_  ? sdat_->Finish()
                                    : cui_ ? cui_->Finish()
                                           : fusion_->Finish();
  AtomicFile file(dir / "tracks.csv");
  WriteTracksCsv(file.stream(), tracks, scenario.evaluation.rate_hz, scenario.duration_s);
  file.Commit();
  if (sdat_) {
    AtomicFile tracklets(dir / "tracklets.csv");
    WriteTrackletsCsv(tracklets.stream(), sdat_->tracklets());
    tracklets.Commit();
  }
  std::vector<ScannerPlacement::Placed> placed;  // with register_scanners only
  if (cui_) placed = cui_->placed_scanners();
  if (fusion_) placed = fusion_->placed_scanners();
  if (!placed.empty()) {
    AtomicFile yaml(dir / "placed_scanners.yaml");
    yaml.stream() << PlacedScannersYaml(placed);
    yaml.Commit();
  }
  return static_cast<int>(tracks.size());
}

}  // namespace footfall
