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
inline constexpr int kColourBits = 4;  ///< The paper's quantization, bits per channel.
inline constexpr int kColourLevels = 1 << kColourBits;
inline constexpr int kColourBins = kColourLevels * kColourLevels * kColourLevels;

/// Bin of an 8-bit RGB pixel quantized to `bits` per channel (1..4; the paper:
/// 4): with n = 2^bits levels, (r >> (8 - bits)) * n^2 + (g >> (8 - bits)) * n +
/// (b >> (8 - bits)), the order of cv::calcHist over channels (R, G, B) of an
/// n x n x n histogram. Coarser bins are CuiFusionConfig::colour_bits' choice.
inline int ColourBin(std::uint8_t r, std::uint8_t g, std::uint8_t b, int bits = kColourBits) {
  const int shift = 8 - bits, n = 1 << bits;
  return (r >> shift) * n * n + (g >> shift) * n + (b >> shift);
}

struct ColourHistogram {
  /// Sum 1. With fewer than 4 bits only the first 2^(3 bits) bins are used.
  std::array<float, kColourBins> bins{};
};

/// The histogram of the pixels of `image` whose centres lie inside `ellipse`
/// (filled as cv::ellipse draws it, clipped to the image); nullopt when no
/// pixel does. Computed with cv::calcHist under the ellipse's mask.
std::optional<ColourHistogram> ComputeColourHistogram(const CameraImage& image,
                                                      const BodyEllipse& ellipse,
                                                      int bits = kColourBits);

/// The paper's Bhattacharyya distance D = sqrt(1 - sum_i sqrt(c(i) c*(i))), in
/// [0, 1] (cv::compareHist with HISTCMP_BHATTACHARYYA, which computes exactly
/// this for normalised histograms).
double BhattacharyyaDistance(const ColourHistogram& a, const ColourHistogram& b);

/// The paper's matching score P_M = exp(-lambda D^2); lambda = 10 in the paper.
double MatchingScore(double bhattacharyya_distance, double lambda);

}  // namespace footfall
