#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "sensors/stream/body_ellipse.h"
#include "sensors/stream/camera.h"

namespace footfall {

/// The appearance model of Cui et al. (2005, Sec. IV.B): the colour histogram
/// c(i), i = 1..N, of the pixels inside a body ellipse, "4-bit quantization of
/// the RGB values. This gives us N = 2^(4x3) = 4096 bins", normalised so that
/// the bins sum to 1.
inline constexpr int kColourLevels = 16;  ///< 4 bits per channel.
inline constexpr int kColourBins = kColourLevels * kColourLevels * kColourLevels;

/// Bin of an 8-bit RGB pixel: (r >> 4) * 256 + (g >> 4) * 16 + (b >> 4), the
/// order of cv::calcHist over channels (R, G, B) of a 16 x 16 x 16 histogram.
inline int ColourBin(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  return (r >> 4) * kColourLevels * kColourLevels + (g >> 4) * kColourLevels + (b >> 4);
}

struct ColourHistogram {
  std::array<float, kColourBins> bins{};  ///< Sum 1.
};

/// The histogram of the pixels of `image` whose centres lie inside `ellipse`
/// (filled as cv::ellipse draws it, clipped to the image); nullopt when no
/// pixel does. Computed with cv::calcHist under the ellipse's mask.
std::optional<ColourHistogram> ComputeColourHistogram(const CameraImage& image,
                                                      const BodyEllipse& ellipse);

/// The paper's Bhattacharyya distance D = sqrt(1 - sum_i sqrt(c(i) c*(i))), in
/// [0, 1] (cv::compareHist with HISTCMP_BHATTACHARYYA, which computes exactly
/// this for normalised histograms).
double BhattacharyyaDistance(const ColourHistogram& a, const ColourHistogram& b);

/// The paper's matching score P_M = exp(-lambda D^2); lambda = 10 in the paper.
double MatchingScore(double bhattacharyya_distance, double lambda);

}  // namespace footfall
