#pragma once

// Internal to trackers/cui (OpenCV types; not part of the trackers' public
// headers, which stay free of OpenCV).

#include <optional>

#include <opencv2/core.hpp>

#include "sensors/stream/body_ellipse.h"
#include "sensors/stream/camera.h"
#include "trackers/cui/colour_histogram.h"

namespace footfall {

/// The part of an image under a body ellipse: the ellipse's bounding box
/// clipped to the image, as a view of the image's RGB bytes (no copy), with
/// the filled ellipse as an 8-bit mask of the same size.
struct EllipseRoi {
  cv::Rect box;    ///< In image pixels.
  cv::Mat pixels;  ///< CV_8UC3 (R, G, B), a view into the CameraImage.
  cv::Mat mask;    ///< CV_8U, 255 inside the ellipse.
};

/// nullopt when the box misses the image.
std::optional<EllipseRoi> MakeEllipseRoi(const CameraImage& image, const BodyEllipse& ellipse);

/// The colour histogram of the masked pixels (ComputeColourHistogram, for a
/// region already cut out); nullopt when the mask is empty.
std::optional<ColourHistogram> HistogramOfRoi(const EllipseRoi& roi, int bits = kColourBits);

}  // namespace footfall
