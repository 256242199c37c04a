#pragma once

#include <filesystem>

#include "sim/fisheye_renderer.h"

namespace tgrsim::sim {

// Returns a BGR picture of a range image: 0..max_range_m through OpenCV's TURBO colour map, black
// where nothing was hit.
cv::Mat RangeToColor(const cv::Mat& range_m, double max_range_m);

// Returns a BGR picture of an id image: one stable colour per id, black for -1.
cv::Mat IdsToColor(const cv::Mat& ids);

// Writes fisheye_rgb.png, fisheye_range.png (colour map), fisheye_range_mm.png (16-bit millimetres)
// and fisheye_instance.png (geom colours) into folder; throws InputError when a file cannot be written.
void WriteFisheyeImages(const FisheyeImages& images, const std::filesystem::path& folder);

}  // namespace tgrsim::sim
