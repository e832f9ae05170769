#include "trackers/cui/image_roi.h"

#include <opencv2/imgproc.hpp>

namespace footfall {

std::optional<EllipseRoi> MakeEllipseRoi(const CameraImage& image, const BodyEllipse& ellipse) {
  const cv::RotatedRect shape(
      cv::Point2f(static_cast<float>(ellipse.x_px), static_cast<float>(ellipse.y_px)),
      cv::Size2f(static_cast<float>(ellipse.w_px), static_cast<float>(ellipse.h_px)),
      static_cast<float>(ellipse.theta_deg));
  EllipseRoi roi;
  roi.box = shape.boundingRect() & cv::Rect(0, 0, image.width_px, image.height_px);
  if (roi.box.empty()) return std::nullopt;
  // CameraImage holds its bytes without padding: a CV_8UC3 header over them.
  const cv::Mat whole(image.height_px, image.width_px, CV_8UC3,
                      const_cast<std::uint8_t*>(image.rgb.data()));
  roi.pixels = whole(roi.box);
  roi.mask = cv::Mat::zeros(roi.box.size(), CV_8U);
  cv::RotatedRect local = shape;
  local.center -= cv::Point2f(static_cast<float>(roi.box.x), static_cast<float>(roi.box.y));
  cv::ellipse(roi.mask, local, cv::Scalar(255), cv::FILLED);
  return roi;
}

}  // namespace footfall
