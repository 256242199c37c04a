#include "sim/atlas_remap.h"

#include <cmath>
#include <random>
#include <span>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace tgrsim::sim {
namespace {

// OpenCV's own resampling, the reference: the alpha dropped, then cv::remap with the maps in
// fixed-point form, bilinear, black outside.
cv::Mat OpenCvRemap(const cv::Mat& atlas_rgba, const cv::Mat& map_x, const cv::Mat& map_y) {
  cv::Mat atlas_rgb;
  cv::cvtColor(atlas_rgba, atlas_rgb, cv::COLOR_RGBA2RGB);
  cv::Mat taps;
  cv::Mat fractions;
  cv::convertMaps(map_x, map_y, taps, fractions, CV_16SC2);
  cv::Mat rgb;
  cv::remap(atlas_rgb, rgb, taps, fractions, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return rgb;
}

cv::Mat RandomAtlas(int width_px, int height_px, uint64_t seed) {
  cv::Mat atlas(height_px, width_px, CV_8UC4);
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int v = 0; v < height_px; ++v) {
    for (int u = 0; u < 4 * width_px; ++u) atlas.ptr<unsigned char>(v)[u] = static_cast<unsigned char>(byte(rng));
  }
  return atlas;
}

std::span<const unsigned char> Bytes(const cv::Mat& atlas) {
  return {atlas.ptr<unsigned char>(), atlas.total() * atlas.elemSize()};
}

int CountDifferentBytes(const cv::Mat& a, const cv::Mat& b) {
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), b.type());
  cv::Mat difference;
  cv::absdiff(a.reshape(1), b.reshape(1), difference);
  return cv::countNonZero(difference);
}

TEST(AtlasRemapTest, EveryPixelIsOpenCvsInsideOnTheEdgeAndOutside) {
  constexpr int kAtlasWidth = 97;
  constexpr int kAtlasHeight = 61;
  const cv::Mat atlas = RandomAtlas(kAtlasWidth, kAtlasHeight, 7);
  // coordinates over the atlas and a margin around it (taps half outside, wholly outside), with
  // every 1/32 fraction, and whole texels and half texels where the rounding to 1/32 ties
  cv::Mat map_x(300, 211, CV_32FC1);
  cv::Mat map_y(300, 211, CV_32FC1);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> x_of(-3.0f, kAtlasWidth + 2.0f);
  std::uniform_real_distribution<float> y_of(-3.0f, kAtlasHeight + 2.0f);
  int pixel = 0;
  for (int v = 0; v < map_x.rows; ++v) {
    for (int u = 0; u < map_x.cols; ++u, ++pixel) {
      float x = x_of(rng);
      float y = y_of(rng);
      if (pixel % 5 == 1) x = std::floor(x);
      if (pixel % 7 == 2) y = std::floor(y) + 0.5f / 32.0f;
      if (pixel % 11 == 3) x = -10.0f;  // the renderer's "outside the field of view"
      map_x.at<float>(v, u) = x;
      map_y.at<float>(v, u) = y;
    }
  }
  const AtlasRemap remap(map_x, map_y, kAtlasWidth, kAtlasHeight);
  cv::Mat rgb;
  remap.Apply(Bytes(atlas), rgb);
  EXPECT_EQ(CountDifferentBytes(rgb, OpenCvRemap(atlas, map_x, map_y)), 0);
}

TEST(AtlasRemapTest, AFisheyeLikeMapOverAWideAtlasIsOpenCvsInRuns) {
  // long runs of pixels inside the atlas (the vectorised path), rows that start and end outside
  constexpr int kAtlasWidth = 640;
  constexpr int kAtlasHeight = 480;
  const cv::Mat atlas = RandomAtlas(kAtlasWidth, kAtlasHeight, 3);
  constexpr int kSize = 512;
  cv::Mat map_x(kSize, kSize, CV_32FC1);
  cv::Mat map_y(kSize, kSize, CV_32FC1);
  for (int v = 0; v < kSize; ++v) {
    for (int u = 0; u < kSize; ++u) {
      const double dx = u - 0.5 * kSize;
      const double dy = v - 0.5 * kSize;
      const double r = std::hypot(dx, dy) / (0.5 * kSize);
      const bool seen = r <= 1.0;
      const double bend = 1.0 + 0.2 * r * r;
      map_x.at<float>(v, u) = seen ? static_cast<float>(0.5 * kAtlasWidth + dx * bend * 1.24) : -10.0f;
      map_y.at<float>(v, u) = seen ? static_cast<float>(0.5 * kAtlasHeight + dy * bend * 0.93) : -10.0f;
    }
  }
  const AtlasRemap remap(map_x, map_y, kAtlasWidth, kAtlasHeight);
  cv::Mat rgb;
  remap.Apply(Bytes(atlas), rgb);
  const cv::Mat expected = OpenCvRemap(atlas, map_x, map_y);
  EXPECT_EQ(CountDifferentBytes(rgb, expected), 0);
  // a second call into the same image gives the same
  rgb.setTo(cv::Scalar::all(77));
  remap.Apply(Bytes(atlas), rgb);
  EXPECT_EQ(CountDifferentBytes(rgb, expected), 0);
}

TEST(AtlasRemapTest, RefusesMapsOfTwoSizesAndAnAtlasOfTheWrongSize) {
  const cv::Mat map_x(4, 5, CV_32FC1, cv::Scalar(1.0f));
  const cv::Mat map_y(4, 6, CV_32FC1, cv::Scalar(1.0f));
  EXPECT_THROW(AtlasRemap(map_x, map_y, 8, 8), std::invalid_argument);
  EXPECT_THROW(AtlasRemap(map_x, map_x, 0, 8), std::invalid_argument);
  const AtlasRemap remap(map_x, map_x, 8, 8);
  const cv::Mat small = RandomAtlas(8, 7, 1);
  cv::Mat rgb;
  try {
    remap.Apply(Bytes(small), rgb);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "AtlasRemap: the atlas holds 224 bytes, expected 256");
  }
}

}  // namespace
}  // namespace tgrsim::sim
