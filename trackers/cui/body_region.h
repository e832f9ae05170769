#pragma once

#include <optional>

#include <Eigen/Core>

#include "sensors/stream/body_ellipse.h"
#include "sensors/stream/camera.h"
#include "trackers/cui/cui_fusion_config.h"

namespace footfall {

/// The body region of a person standing on `ground_W` in an image of `camera`
/// (Cui et al. 2005, Sec. IV.A: body_height_m tall, body_width_m wide, upright;
/// ComputeBodyEllipse), when it is usable for an appearance model or a
/// mean-shift step: in front of the camera, at least min_ellipse_height_px
/// tall, and with at least min_ellipse_in_image of its bounding box inside the
/// image. nullopt otherwise (the vision subsystem then gives no observation,
/// and the object goes on with the laser alone, as in the paper's Situation I).
std::optional<BodyEllipse> UsableBodyRegion(const CameraCalibration& camera,
                                            const Eigen::Vector2d& ground_W,
                                            const CuiFusionConfig& config);

/// The ground point whose body ellipse is centred on `centre_px`
/// (GroundFromEllipseCentre at body_height_m).
std::optional<Eigen::Vector2d> GroundFromBodyRegion(const CameraCalibration& camera,
                                                    const Eigen::Vector2d& centre_px,
                                                    const CuiFusionConfig& config);

/// J = d ground / d centre: how the ground point of a body region centred on
/// `centre_px` moves per pixel of that centre (columns: per pixel in x, in y),
/// by central differences of GroundFromBodyRegion one pixel either side.
/// nullopt where a neighbouring pixel has no ground point (at the horizon).
std::optional<Eigen::Matrix2d> GroundPerPixel(const CameraCalibration& camera,
                                              const Eigen::Vector2d& centre_px,
                                              const CuiFusionConfig& config);

}  // namespace footfall
