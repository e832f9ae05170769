#include "trackers/cui/colour_histogram.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "base/check.h"
#include "trackers/cui/image_roi.h"

namespace footfall {

std::optional<ColourHistogram> ComputeColourHistogram(const CameraImage& image,
                                                      const BodyEllipse& ellipse,
                                                      int bits) {
  const std::optional<EllipseRoi> roi = MakeEllipseRoi(image, ellipse);
  return roi ? HistogramOfRoi(*roi, bits) : std::nullopt;
}

std::optional<ColourHistogram> HistogramOfRoi(const EllipseRoi& roi, int bits) {
  FOOTFALL_CHECK(bits >= 1 && bits <= kColourBits);
  const int channels[] = {0, 1, 2};
  const int n = 1 << bits;
  const int sizes[] = {n, n, n};
  const float range[] = {0, 256};
  const float* ranges[] = {range, range, range};
  cv::Mat hist;
  cv::calcHist(&roi.pixels, 1, channels, roi.mask, hist, 3, sizes, ranges);
  const double total = cv::sum(hist)[0];
  if (total <= 0) return std::nullopt;
  ColourHistogram h;
  const float* data = hist.ptr<float>();
  for (int i = 0; i < n * n * n; ++i) h.bins[i] = static_cast<float>(data[i] / total);
  return h;
}

double BhattacharyyaDistance(const ColourHistogram& a, const ColourHistogram& b) {
  const cv::Mat ma(1, kColourBins, CV_32F, const_cast<float*>(a.bins.data()));
  const cv::Mat mb(1, kColourBins, CV_32F, const_cast<float*>(b.bins.data()));
  return cv::compareHist(ma, mb, cv::HISTCMP_BHATTACHARYYA);
}

double MatchingScore(double bhattacharyya_distance, double lambda) {
  return std::exp(-lambda * bhattacharyya_distance * bhattacharyya_distance);
}

}  // namespace footfall
