#include "render/hdl_points.h"

#include "sensors/io/velodyne_calibration_io.h"
#include "sensors/io/velodyne_pcap.h"

namespace footfall {

void AppendHdlPoints(const std::filesystem::path& pcap_file,
                     const std::filesystem::path& labels_file,
                     const std::filesystem::path& calibration_yaml, const Eigen::Isometry3d& X_WS,
                     const MountTrajectory& trajectory, std::vector<LaserPoint>* out) {
  const VelodyneCalibration calibration = ReadVelodyneCalibration(calibration_yaml);
  ReadVelodynePcap(
      pcap_file, calibration,
      {.labels_file = labels_file, .X_WS = X_WS, .trajectory = trajectory},
      [&](LaserSweep&& sweep) {
        const std::size_t lasers = static_cast<std::size_t>(sweep.num_lasers);
        for (std::size_t i = 0; i < sweep.returns.size(); ++i) {
          if ((i / lasers) % kHdlColumnStride != 0) continue;
          const LaserReturn& r = sweep.returns[i];
          if (!r.has_return || r.p_W.z() < kHdlMinHeightM || r.p_W.z() > kHdlMaxHeightM) {
            continue;
          }
          out->push_back({r.t_s, r.p_W.x(), r.p_W.y(), r.label.kind, r.label.id});
        }
      });
}

}  // namespace footfall
