#include "sim/render_images.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/input_error.h"

namespace tgrsim::sim {
namespace {

constexpr double kMillimetresPerMetre = 1000.0;
constexpr double kPictureMaxRangeM = 8.0;  // colour scale of fisheye_range.png

void Write(const std::filesystem::path& path, const cv::Mat& image) {
  bool written = false;
  try {
    written = cv::imwrite(path.string(), image);
  } catch (const cv::Exception& error) {
    throw InputError(path.string() + ": cannot be written (" + error.what() + ")");
  }
  if (!written) throw InputError(path.string() + ": cannot be written");
}

}  // namespace

cv::Mat RangeToColor(const cv::Mat& range_m, double max_range_m) {
  cv::Mat scaled;
  range_m.convertTo(scaled, CV_8UC1, 255.0 / max_range_m);
  cv::Mat color;
  cv::applyColorMap(scaled, color, cv::COLORMAP_TURBO);
  color.setTo(cv::Scalar::all(0), range_m == 0.0f);
  return color;
}

cv::Mat IdsToColor(const cv::Mat& ids) {
  cv::Mat color(ids.size(), CV_8UC3, cv::Scalar::all(0));
  for (int v = 0; v < ids.rows; ++v) {
    for (int u = 0; u < ids.cols; ++u) {
      const int id = ids.at<int>(v, u);
      if (id < 0) continue;
      const unsigned hash = static_cast<unsigned>(id + 1) * 2654435761u;  // Knuth's multiplicative hash
      color.at<cv::Vec3b>(v, u) = cv::Vec3b(hash & 255u, (hash >> 8) & 255u, (hash >> 16) & 255u);
    }
  }
  return color;
}

void WriteFisheyeImages(const FisheyeImages& images, const std::filesystem::path& folder) {
  if (!images.color_rgb.empty()) {
    cv::Mat bgr;
    cv::cvtColor(images.color_rgb, bgr, cv::COLOR_RGB2BGR);
    Write(folder / "fisheye_rgb.png", bgr);
  }
  if (!images.range_m.empty()) {
    Write(folder / "fisheye_range.png", RangeToColor(images.range_m, kPictureMaxRangeM));
    cv::Mat millimetres;
    images.range_m.convertTo(millimetres, CV_16UC1, kMillimetresPerMetre);
    Write(folder / "fisheye_range_mm.png", millimetres);
  }
  if (!images.geom_id.empty()) Write(folder / "fisheye_instance.png", IdsToColor(images.geom_id));
}

}  // namespace tgrsim::sim
