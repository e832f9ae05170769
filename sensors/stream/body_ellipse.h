#pragma once

#include <Eigen/Core>
#include <optional>

#include "sensors/stream/camera.h"

namespace footfall {

/// The body region of Cui et al. (2005, Sec. IV.A and Fig. 2b) in an image: "a
/// human is with average height (e.g. 170cm) and width (e.g. 50cm), and always
/// stands vertically upward on the ground", so the ellipse follows from the
/// feet position alone.
///
/// Construction (the paper gives none in detail; this is footfall's): a
/// vertical segment from the ground point g to g + height_m z, and a
/// horizontal segment of width_m through its middle, across the camera's line
/// of sight, each projected through the full calibration (distortion
/// included). Centre (x, y) = image of the middle; h = length of the image of
/// the vertical segment; w = length of the image of the horizontal one; theta
/// = rotation of the h axis from the image's downward vertical, i.e. the angle
/// of the w axis from image +x towards image +y (clockwise on screen, as
/// cv::ellipse and cv::RotatedRect take it), degrees in (-90, 90].
struct BodyEllipse {
  double x_px{0.0};
  double y_px{0.0};
  double w_px{0.0};  ///< Full length of the width axis.
  double h_px{0.0};  ///< Full length of the height axis.
  double theta_deg{0.0};
};

/// nullopt when any of the five points is not in front of the camera.
std::optional<BodyEllipse> ComputeBodyEllipse(const CameraCalibration& camera,
                                              const Eigen::Vector2d& ground_W, double height_m,
                                              double width_m);

/// The ground point of a body whose ellipse centre (x_px, y_px) a tracker
/// found: Cui's "inversely calculate corresponding feet position", the ray
/// through the centre met with the horizontal plane z = height_m / 2.
/// nullopt when the ray does not descend to that plane in front of the camera.
std::optional<Eigen::Vector2d> GroundFromEllipseCentre(const CameraCalibration& camera,
                                                       const Eigen::Vector2d& centre_px,
                                                       double height_m);

}  // namespace footfall
