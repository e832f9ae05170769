#pragma once

#include <string>

#include <Eigen/Geometry>

namespace footfall {

/// A sensor pose given on the command line, "X,Y,Z" or "X,Y,Z,YAW_DEG" (metres,
/// degrees counter-clockwise about +z, as in scenario files); empty text is
/// the identity. @throws InputError naming `option` and the bad field.
Eigen::Isometry3d ParsePoseOption(const std::string& option, const std::string& text);

}  // namespace footfall
