#include "sensors/io/mount_trajectory_csv.h"

#include "base/atomic_file.h"
#include "base/check.h"
#include "base/number_text.h"
#include "base/pose_config.h"

namespace footfall {

void WriteMountTrajectoryCsv(const MountTrajectory& trajectory, const std::filesystem::path& file) {
  FOOTFALL_CHECK(!trajectory.empty());
  AtomicFile out(file);
  std::ostream& s = out.stream();
  s << "t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg\n";
  for (const TimedPose& w : trajectory.waypoints()) {
    const PoseConfig p = PoseConfig::FromIsometry(w.X_WS);
    s << ShortestText(w.t_s);
    for (const double v : {p.position_m.x(), p.position_m.y(), p.position_m.z(), p.roll_deg,
                           p.pitch_deg, p.yaw_deg}) {
      s << ',' << ShortestText(v);
    }
    s << '\n';
  }
  out.Commit();
}

}  // namespace footfall
