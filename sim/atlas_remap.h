#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

namespace tgrsim::sim {

// The colour pass's resampling of the cube-map atlas into the fisheye image: each output pixel
// blends the four texels around its map coordinate, to the bit as cv::remap does with INTER_LINEAR,
// BORDER_CONSTANT 0 and the maps in OpenCV's fixed-point form (cv::convertMaps to CV_16SC2:
// coordinates rounded to 1/32 texel, weights (32 - fx)(32 - fy) 32 ... in 1/32768, the sum rounded
// half up), but reading the atlas as RGBA bytes, as GL stores it, and sorting the pixels once into
// runs (outside the atlas, wholly inside it, on its edge) instead of testing every pixel's taps on
// every call (docs/benchmarks.md).
class AtlasRemap {
 public:
  AtlasRemap() = default;

  // `map_x`, `map_y`: CV_32FC1, one atlas coordinate (texel centres at integers) per output pixel;
  // the atlas is atlas_width_px x atlas_height_px texels. Throws std::invalid_argument if the maps
  // differ in size or type, or the atlas is empty or more than 32767 texels wide or high.
  AtlasRemap(const cv::Mat& map_x, const cv::Mat& map_y, int atlas_width_px, int atlas_height_px);

  // Resamples `atlas_rgba` (atlas_height_px rows of atlas_width_px RGBA texels, tightly packed)
  // into `rgb` (made CV_8UC3 of the maps' size; its alpha dropped). Throws std::invalid_argument if
  // the atlas holds another number of bytes.
  void Apply(std::span<const unsigned char> atlas_rgba, cv::Mat& rgb) const;

 private:
  enum class RunKind : uint8_t { kOutside, kInside, kEdge };
  struct Run {
    int32_t begin;  // output pixels [begin, end), all of one kind
    int32_t end;
    RunKind kind;
  };

  int width_px_{0};
  int height_px_{0};
  int atlas_width_px_{0};
  int atlas_height_px_{0};
  // per output pixel: inside the atlas its top-left tap's texel index; on the edge that tap's column
  // and row as two 16-bit halves (one or both outside the atlas)
  std::vector<int32_t> top_left_;
  std::vector<uint16_t> fraction_;  // per output pixel: 32 fy + fx, the coordinate's 1/32 fractions
  std::vector<Run> runs_;           // row by row, left to right, covering every pixel
  std::vector<size_t> row_run_;     // per output row: its first run; one more entry at the end
};

}  // namespace tgrsim::sim
