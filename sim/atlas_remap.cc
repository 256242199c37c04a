#include "sim/atlas_remap.h"

#include <cstring>
#include <stdexcept>
#include <string>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace tgrsim::sim {
namespace {

constexpr int kFractionBits = 5;  // OpenCV's INTER_BITS: 32 steps per texel
constexpr int kFractionMask = (1 << kFractionBits) - 1;
constexpr int kSteps = 1 << kFractionBits;
constexpr int kWeightBits = 15;  // OpenCV's INTER_REMAP_COEF_BITS

// One pixel on the atlas's edge, its top-left tap at (x, y): taps outside the atlas count as black
// (BORDER_CONSTANT 0).
void BlendEdge(const unsigned char* atlas, int atlas_width, int atlas_height, int x, int y, int fx, int fy, unsigned char* rgb) {
  const int weights[4] = {(kSteps - fx) * (kSteps - fy) * kSteps, fx * (kSteps - fy) * kSteps, (kSteps - fx) * fy * kSteps,
                          fx * fy * kSteps};
  int sums[3] = {0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    const int tap_x = x + (k & 1);
    const int tap_y = y + (k >> 1);
    if (tap_x < 0 || tap_y < 0 || tap_x >= atlas_width || tap_y >= atlas_height) continue;
    const unsigned char* texel =
        atlas + (static_cast<size_t>(tap_y) * static_cast<size_t>(atlas_width) + static_cast<size_t>(tap_x)) * 4;
    for (int c = 0; c < 3; ++c) sums[c] += weights[k] * texel[c];
  }
  for (int c = 0; c < 3; ++c) rgb[c] = static_cast<unsigned char>((sums[c] + (1 << (kWeightBits - 1))) >> kWeightBits);
}

// Pixels [begin, end), each with its four taps inside the atlas. The blend is the weights' sum
// factored: 32 ((32 - fy) (a (32 - fx) + b fx) + fy (c (32 - fx) + d fx)), the same integers, so
// (sum + 2^14) >> 15 is (inner + 2^9) >> 10.
void BlendInside(const unsigned char* atlas, size_t row_bytes, const int32_t* top_left, const uint16_t* fraction,
                 unsigned char* rgb, int32_t begin, int32_t end) {
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  const __m128i half = _mm_set1_epi32(1 << (kWeightBits - kFractionBits - 1));
  for (int32_t p = begin; p < end; ++p) {
    const int fx = fraction[p] & kFractionMask;
    const int fy = fraction[p] >> kFractionBits;
    const unsigned char* top = atlas + static_cast<size_t>(top_left[p]) * 4;
    // two texels of a row as 16-bit lanes, then interleaved (left, right) per channel
    __m128i upper = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(top)), zero);
    __m128i lower = _mm_unpacklo_epi8(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(top + row_bytes)), zero);
    const __m128i across = _mm_set1_epi32((fx << 16) | (kSteps - fx));
    upper = _mm_madd_epi16(_mm_unpacklo_epi16(upper, _mm_srli_si128(upper, 8)), across);
    lower = _mm_madd_epi16(_mm_unpacklo_epi16(lower, _mm_srli_si128(lower, 8)), across);
    // each row's blend is at most 255 * 32: it packs into 16 bits
    const __m128i down = _mm_set1_epi32((fy << 16) | (kSteps - fy));
    __m128i blend = _mm_madd_epi16(_mm_unpacklo_epi16(_mm_packs_epi32(upper, upper), _mm_packs_epi32(lower, lower)), down);
    blend = _mm_srai_epi32(_mm_add_epi32(blend, half), kWeightBits - kFractionBits);
    blend = _mm_packus_epi16(_mm_packs_epi32(blend, blend), zero);
    const auto texel = static_cast<uint32_t>(_mm_cvtsi128_si32(blend));
    std::memcpy(rgb + static_cast<size_t>(p) * 3, &texel, 3);
  }
#else
  for (int32_t p = begin; p < end; ++p) {
    const int fx = fraction[p] & kFractionMask;
    const int fy = fraction[p] >> kFractionBits;
    const unsigned char* top = atlas + static_cast<size_t>(top_left[p]) * 4;
    const unsigned char* bottom = top + row_bytes;
    for (int c = 0; c < 3; ++c) {
      const int upper = top[c] * (kSteps - fx) + top[4 + c] * fx;
      const int lower = bottom[c] * (kSteps - fx) + bottom[4 + c] * fx;
      rgb[static_cast<size_t>(p) * 3 + static_cast<size_t>(c)] = static_cast<unsigned char>(
          (upper * (kSteps - fy) + lower * fy + (1 << (kWeightBits - kFractionBits - 1))) >> (kWeightBits - kFractionBits));
    }
  }
#endif
}

}  // namespace

AtlasRemap::AtlasRemap(const cv::Mat& map_x, const cv::Mat& map_y, int atlas_width_px, int atlas_height_px)
    : width_px_(map_x.cols), height_px_(map_x.rows), atlas_width_px_(atlas_width_px), atlas_height_px_(atlas_height_px) {
  if (map_x.type() != CV_32FC1 || map_y.type() != CV_32FC1 || map_x.size() != map_y.size() || map_x.empty()) {
    throw std::invalid_argument("AtlasRemap: the maps must be two non-empty CV_32FC1 images of one size");
  }
  if (atlas_width_px < 1 || atlas_height_px < 1 || atlas_width_px > 32767 || atlas_height_px > 32767) {
    throw std::invalid_argument("AtlasRemap: the atlas must be 1..32767 texels wide and high, got " +
                                std::to_string(atlas_width_px) + " x " + std::to_string(atlas_height_px));
  }
  // OpenCV's own quantisation of the coordinates, so that every pixel takes the taps and weights
  // cv::remap would give it
  cv::Mat taps;
  cv::Mat fractions;
  cv::convertMaps(map_x, map_y, taps, fractions, CV_16SC2);
  const size_t num_pixels = static_cast<size_t>(width_px_) * static_cast<size_t>(height_px_);
  top_left_.assign(num_pixels, 0);
  fraction_.assign(num_pixels, 0);
  std::vector<RunKind> kind(num_pixels, RunKind::kOutside);
  for (int v = 0; v < height_px_; ++v) {
    const auto* tap_row = taps.ptr<int16_t>(v);
    const auto* fraction_row = fractions.ptr<uint16_t>(v);
    for (int u = 0; u < width_px_; ++u) {
      const size_t p = static_cast<size_t>(v) * static_cast<size_t>(width_px_) + static_cast<size_t>(u);
      const int x = tap_row[2 * u];
      const int y = tap_row[2 * u + 1];
      fraction_[p] = fraction_row[u];
      if (x >= 0 && y >= 0 && x + 1 < atlas_width_px && y + 1 < atlas_height_px) {
        kind[p] = RunKind::kInside;
        top_left_[p] = static_cast<int32_t>(y * atlas_width_px + x);
      } else if (x + 1 >= 0 && y + 1 >= 0 && x < atlas_width_px && y < atlas_height_px) {
        kind[p] = RunKind::kEdge;
        top_left_[p] = static_cast<int32_t>(static_cast<uint32_t>(static_cast<uint16_t>(x)) |
                                            (static_cast<uint32_t>(static_cast<uint16_t>(y)) << 16));
      }
    }
  }
  row_run_.assign(static_cast<size_t>(height_px_) + 1, 0);
  for (int v = 0; v < height_px_; ++v) {
    const auto row = static_cast<int32_t>(v * width_px_);
    for (int32_t u = 0; u < width_px_;) {
      const RunKind run_kind = kind[static_cast<size_t>(row + u)];
      int32_t end = u + 1;
      while (end < width_px_ && kind[static_cast<size_t>(row + end)] == run_kind) ++end;
      runs_.push_back({row + u, row + end, run_kind});
      u = end;
    }
    row_run_[static_cast<size_t>(v) + 1] = runs_.size();
  }
}

void AtlasRemap::Apply(std::span<const unsigned char> atlas_rgba, cv::Mat& rgb) const {
  const size_t atlas_bytes = static_cast<size_t>(atlas_width_px_) * static_cast<size_t>(atlas_height_px_) * 4;
  if (atlas_rgba.size() != atlas_bytes) {
    throw std::invalid_argument("AtlasRemap: the atlas holds " + std::to_string(atlas_rgba.size()) + " bytes, expected " +
                                std::to_string(atlas_bytes));
  }
  rgb.create(height_px_, width_px_, CV_8UC3);
  unsigned char* const out = rgb.ptr<unsigned char>();
  const unsigned char* const atlas = atlas_rgba.data();
  const size_t row_bytes = static_cast<size_t>(atlas_width_px_) * 4;
  cv::parallel_for_(cv::Range(0, height_px_), [&](const cv::Range& rows) {
    for (size_t r = row_run_[static_cast<size_t>(rows.start)]; r < row_run_[static_cast<size_t>(rows.end)]; ++r) {
      const Run& run = runs_[r];
      switch (run.kind) {
        case RunKind::kOutside:
          std::memset(out + static_cast<size_t>(run.begin) * 3, 0, static_cast<size_t>(run.end - run.begin) * 3);
          break;
        case RunKind::kInside: BlendInside(atlas, row_bytes, top_left_.data(), fraction_.data(), out, run.begin, run.end); break;
        case RunKind::kEdge:
          for (int32_t p = run.begin; p < run.end; ++p) {
            const auto packed = static_cast<uint32_t>(top_left_[static_cast<size_t>(p)]);
            const int x = static_cast<int16_t>(packed & 0xFFFFu);
            const int y = static_cast<int16_t>(packed >> 16);
            const int fx = fraction_[static_cast<size_t>(p)] & kFractionMask;
            const int fy = fraction_[static_cast<size_t>(p)] >> kFractionBits;
            BlendEdge(atlas, atlas_width_px_, atlas_height_px_, x, y, fx, fy, out + static_cast<size_t>(p) * 3);
          }
          break;
      }
    }
  });
}

}  // namespace tgrsim::sim
