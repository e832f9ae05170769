#include "render/camera_recorder.h"

#include <cmath>

#include "base/atomic_file.h"
#include "base/check.h"
#include "base/number_text.h"
#include "render/ground_truth_images.h"
#include "render/overlay.h"
#include "sensors/io/camera_calibration_io.h"

namespace footfall {

const char* const kCameraCsvHeader =
    "frame,t_s,id,pixels,bb_left_px,bb_top_px,bb_width_px,bb_height_px,ellipse_x_px,"
    "ellipse_y_px,ellipse_w_px,ellipse_h_px,ellipse_theta_deg";

struct CameraRecorder::Impl {
  CameraRenderer renderer;
  AtomicFile csv;
  overlay::AtomicVideo video;
  std::filesystem::path yaml_path;
  std::unique_ptr<GroundTruthImageWriter> images;  // when write_ground_truth_images
  CameraFrame latest;
  std::map<int, int> pixels;

  Impl(const SceneConfig& scene, const CameraConfig& config, const CameraCalibration& calibration,
       const std::string& name, std::uint64_t seed, const std::filesystem::path& out_dir)
      : renderer(scene, config, calibration, name, seed),
        csv(out_dir / ("camera_" + name + ".csv")),
        video(
            out_dir / CameraVideoFile(name, config), config.fps, calibration.intrinsics.width_px,
            calibration.intrinsics.height_px,
            config.video_codec == "ffv1" ? overlay::VideoCodec::kFfv1 : overlay::VideoCodec::kH264),
        yaml_path(out_dir / ("camera_" + name + ".yaml")) {
    if (config.write_ground_truth_images) {
      images = std::make_unique<GroundTruthImageWriter>(out_dir, name);
    }
  }
};

std::string CameraVideoFile(const std::string& name, const CameraConfig& config) {
  return "camera_" + name + (config.video_codec == "ffv1" ? ".avi" : ".mp4");
}

namespace {
CameraCalibration WithPose(CameraCalibration c, const Eigen::Isometry3d& X_WC) {
  c.X_WC = X_WC;
  return c;
}
}  // namespace

CameraRecorder::CameraRecorder(const SceneConfig& scene, const CameraConfig& config,
                               const Eigen::Isometry3d& X_WC, const std::string& name,
                               std::uint64_t master_seed, const std::filesystem::path& out_dir) {
  // MakeCameraCalibration reads the intrinsics; the pose is the one given.
  const CameraCalibration calibration =
      WithPose(MakeCameraCalibration(config, Eigen::Isometry3d::Identity()), X_WC);
  impl_ = std::make_unique<Impl>(scene, config, calibration, name, master_seed, out_dir);
  impl_->csv.stream() << kCameraCsvHeader << "\n";
}

CameraRecorder::~CameraRecorder() = default;

double CameraRecorder::FrameTime(std::int64_t k) const {
  return static_cast<double>(k) / impl_->renderer.config().fps;
}

void CameraRecorder::Frame(const World& world, double t_s) {
  FOOTFALL_CHECK(t_s == FrameTime(frames_));
  Impl& s = *impl_;
  s.renderer.Render(world, frames_, t_s, &s.latest);
  s.pixels.clear();
  cv::Mat bgr = overlay::ToBgr(s.latest.image);
  std::ostream& out = s.csv.stream();
  const std::string frame = std::to_string(frames_);
  const std::string t = ShortestText(t_s);
  auto number = [](double v) { return ShortestText(std::round(v * 1000.0) / 1000.0); };
  for (const PersonInImage& p : s.latest.persons) {
    s.pixels[p.id] = p.pixels;
    out << frame << ',' << t << ',' << p.id << ',' << p.pixels << ',';
    if (p.pixels > 0) {
      out << number(p.bb_left_px) << ',' << number(p.bb_top_px) << ',' << number(p.bb_width_px)
          << ',' << number(p.bb_height_px) << ',';
    } else {
      out << ",,,,";
    }
    if (p.ellipse) {
      const BodyEllipse& e = *p.ellipse;
      out << number(e.x_px) << ',' << number(e.y_px) << ',' << number(e.w_px) << ','
          << number(e.h_px) << ',' << number(e.theta_deg) << '\n';
      if (s.renderer.config().video_ellipses) {
        overlay::DrawEllipse(&bgr, e, overlay::IdColour(p.id), 2);
      }
    } else {
      out << ",,,,\n";
    }
  }
  s.video.Write(bgr);
  if (s.images) s.images->Write(s.latest);
  ++frames_;
}

int CameraRecorder::Pixels(int id) const {
  const auto it = impl_->pixels.find(id);
  return it == impl_->pixels.end() ? 0 : it->second;
}

const CameraFrame& CameraRecorder::latest() const {
  FOOTFALL_CHECK(frames_ > 0);
  return impl_->latest;
}

void CameraRecorder::Finish() {
  Impl& s = *impl_;
  WriteCameraCalibration(s.yaml_path, s.renderer.calibration());
  s.video.Commit();
  s.csv.Commit();
  if (s.images) s.images->Commit();
}

}  // namespace footfall
