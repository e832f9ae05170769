#pragma once

#include <Eigen/Geometry>
#include <filesystem>
#include <optional>

#include "base/archive.h"
#include "sensors/stream/camera.h"

namespace footfall {

/// A camera calibrated with Tsai's method (R. Y. Tsai 1987; the model Cui et
/// al. 2005 calibrated with), as the `tsai:` block of a camera entry, with the
/// names and units of R. Willson's reference implementation (its camera
/// parameters and calibration constants) so that its output copies over:
///
///   p_C = R p_W + T,  R = Rz(rz) Ry(ry) Rx(rx)   (Willson's r1..r9; world in mm)
///   Xu = f x_C / z_C,  Yu = f y_C / z_C,  Xu = Xd (1 + kappa1 r^2), ...
///   u = sx Xd / dpx + Cx,  v = Yd / dpy + Cy
///
/// CalibrationFromTsai (sensors/stream/camera.h, docs/camera.md) converts it to
/// OpenCV's model for the entry's width_px x height_px image. The camera frame
/// of R, T is OpenCV's (x right, y down, z forward).
struct TsaiConfig {
  double f_mm{4.5};  ///< Effective focal length. @pre > 0
  /// Radial distortion, distorted to undistorted. @pre in [-0.1, 0.1]
  double kappa1_per_mm2{0.0};
  double cx_px{319.5};    ///< Image centre Cx, frame-buffer pixels.
  double cy_px{239.5};    ///< Image centre Cy.
  double sx{1.0};         ///< Horizontal scale factor. @pre > 0
  double dpx_mm{0.0129};  ///< Effective pixel pitch dx Ncx / Nfx. @pre > 0
  double dpy_mm{0.0129};  ///< Pixel pitch dy. @pre > 0
  double rx_rad{0.0};     ///< Willson's Rx, Ry, Rz (camera from world).
  double ry_rad{0.0};
  double rz_rad{0.0};
  double tx_mm{0.0};  ///< Willson's Tx, Ty, Tz (camera from world), mm.
  double ty_mm{0.0};
  double tz_mm{0.0};

  TsaiParameters ToParameters() const;
  void Serialize(Archive& a);
};

/// The keys of a `sensors:` entry of `type: camera` (docs/camera.md): a
/// calibrated colour camera rendered with OSMesa. The pose is the entry's
/// `pose` (X_WS, base/pose_config.h) with the optical axis along the sensor's
/// +x (CameraFromSensorFrame): yaw_deg turns the camera about the vertical,
/// pitch_deg 35 tilts it 35 degrees down towards the ground.
///
/// Defaults imitate the camera of Cui et al. (2005, Sec. VII): "4.5mm lens with
/// a diagonal angle of about 98degree, and a slant angle of 30-45 degree
/// towards the ground"; 640 x 480 and 15 frames per second (Sec. VII states
/// neither; the figures' frame numbers and their real-time claim fit a
/// 640 x 480 video camera at 15 fps). The focal length in pixels follows from
/// the diagonal field of view: fx = fy = (diagonal / 2) / tan(fov / 2), 347.7
/// px at the defaults (a 4.5 mm lens over 12.9 um pixels). The paper's lens
/// distorted (a 98 degree lens does), but its coefficients are not given, so
/// distortion is zero unless set here or by a calibration file.
///
///   sensors:
///     - name: cam0
///       type: camera
///       pose: {position_m: [0, -8, 4], yaw_deg: 90, pitch_deg: 35}
///       fps: 15
///       noise_sigma: 2
struct CameraConfig {
  int width_px{640};   ///< @pre in [16, 8192]
  int height_px{480};  ///< @pre in [16, 8192]
  /// Diagonal field of view of the undistorted pinhole. @pre in (1, 170)
  double diagonal_fov_deg{98.0};
  double fps{15.0};             ///< Frames at t = k / fps. @pre in (0, 240]
  CameraDistortion distortion;  ///< k1, k2, p1, p2, k3 (OpenCV). Each in [-10, 10].
  /// An OpenCV FileStorage YAML file (sensors/io/camera_calibration_io.h); when
  /// set, its image size, camera matrix and distortion replace width_px,
  /// height_px, diagonal_fov_deg and distortion (its pose, if any, is ignored:
  /// the pose is the sensor entry's).
  std::filesystem::path calibration;
  /// Tsai-model parameters (TsaiConfig); when set, they give the image centre,
  /// focal length and distortion (replacing diagonal_fov_deg and the
  /// distortion keys) and the camera's pose (the sensor entry then has no
  /// `pose`). Not together with `calibration`.
  std::optional<TsaiConfig> tsai;

  /// Shutter time; motion blur spreads over [t - exposure_s, t]. @pre in [0, 1]
  double exposure_s{0.01};
  /// Linear scale of the rendered intensity before 8-bit clipping. @pre in (0, 16]
  double gain{1.0};
  /// Sensor noise, 1-sigma in 8-bit digital numbers, Gaussian, independent per
  /// pixel and channel. @pre in [0, 64]
  double noise_sigma{0.0};
  /// Images averaged over the exposure for motion blur; 1 renders the frame's
  /// instant only. @pre in [1, 64]
  int motion_blur_subframes{1};

  /// The body ellipse of ground truth (Cui et al. Fig. 2b): a person of this
  /// height and width standing upright on their ground point. @pre > 0
  double ellipse_height_m{1.70};
  double ellipse_width_m{0.50};  ///< @pre > 0

  /// Also write each frame's instance and depth images as PNGs into
  /// camera_NAME_gt/ (render/ground_truth_images.h). Off by default: about
  /// 20 kB per frame at 640 x 480 (measured on the test plaza), 1 GB an hour
  /// at 15 fps, some 20 times the video.
  bool write_ground_truth_images{false};

  /// How the camera's video (CameraRecorder) is encoded: "h264" writes
  /// camera_NAME.mp4 (H.264, else MPEG-4 part 2), small but lossy at a bitrate
  /// OpenCV chooses and no key can raise (opencv/opencv#8961): on
  /// exhibition_hall 0.95 MB a minute, too coarse for the 4096-bin appearance
  /// models of Cui et al. (docs/cui.md). "ffv1" writes camera_NAME.avi (FFV1,
  /// lossless: every frame reads back bit-identical), for trackers that read
  /// the recording (`footfall track cui --video`): on exhibition_hall 9.2 MB a
  /// minute (docs/camera.md). @pre "h264" or "ffv1"
  std::string video_codec{"h264"};
  /// Draw each person's ground-truth body ellipse into the video, in the
  /// person's colour. Off, the video holds the rendered images exactly as the
  /// trackers of `footfall run` see them (a tracker reading the video would
  /// otherwise see the ellipses too).
  bool video_ellipses{true};

  void Serialize(Archive& a);
};

/// The camera's calibration: intrinsics and distortion from `config` (or its
/// calibration file), X_WC = X_WS * CameraFromSensorFrame(); with a Tsai
/// block, everything from CalibrationFromTsai (X_WS is not used).
/// @throws InputError when the calibration file cannot be read.
CameraCalibration MakeCameraCalibration(const CameraConfig& config, const Eigen::Isometry3d& X_WS);

/// fx = fy for a pinhole of this size and diagonal field of view.
double FocalLengthFromDiagonalFov(int width_px, int height_px, double diagonal_fov_deg);

}  // namespace footfall
