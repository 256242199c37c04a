#include "harness/h264_writer.h"

#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/input_error.h"

namespace tgrsim::harness {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// A frame with structure an encoder must keep: a moving bright box and a label on a gradient.
cv::Mat TestFrame(int index) {
  cv::Mat bgr(240, 320, CV_8UC3);
  for (int r = 0; r < bgr.rows; ++r) {
    for (int c = 0; c < bgr.cols; ++c) bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(uchar(c * 255 / 320), uchar(r), 90);
  }
  cv::rectangle(bgr, cv::Rect(20 + 4 * index, 60, 60, 100), cv::Scalar(255, 255, 255), cv::FILLED);
  cv::putText(bgr, "T" + std::to_string(index), cv::Point(200, 200), cv::FONT_HERSHEY_SIMPLEX, 1.0, cv::Scalar(0, 0, 255), 2);
  return bgr;
}

fs::path TempFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "tgrsim_h264_writer_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(H264WriterTest, OpenCvDecodesEveryFrameCloseToWhatWasWritten) {
  const fs::path path = TempFile("video.mp4");
  {
    H264Writer writer(path, 25.0);
    for (int k = 0; k < 30; ++k) writer.Write(TestFrame(k));
    writer.Close();
  }
  // decoded by OpenCV's FFmpeg reader, an independent path through the file
  cv::VideoCapture capture(path.string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_WIDTH)), 320);
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_HEIGHT)), 240);
  EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), 25.0, 1e-6);
  const int fourcc = static_cast<int>(capture.get(cv::CAP_PROP_FOURCC));
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(&fourcc), 4), "avc1");
  cv::Mat decoded;
  int frames = 0;
  while (capture.read(decoded)) {
    ASSERT_LT(frames, 30);
    EXPECT_GT(cv::PSNR(decoded, TestFrame(frames)), 30.0) << "frame " << frames;  // the box moved by 4 px a frame
    ++frames;
  }
  EXPECT_EQ(frames, 30);
}

TEST(H264WriterTest, BadFramesAndPathsAreRefusedNamingTheFile) {
  const fs::path path = TempFile("bad.mp4");
  H264Writer writer(path, 25.0);
  try {
    writer.Write(cv::Mat(241, 320, CV_8UC3, cv::Scalar(0)));
    FAIL() << "an odd height was accepted";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("bad.mp4"));
    EXPECT_THAT(error.what(), HasSubstr("320 x 241"));
  }
  writer.Write(TestFrame(0));
  EXPECT_THROW(writer.Write(cv::Mat(120, 160, CV_8UC3, cv::Scalar(0))), InputError);  // another size
  writer.Close();

  H264Writer nowhere(fs::path("/nonexistent-folder") / "x.mp4", 25.0);
  try {
    nowhere.Write(TestFrame(0));
    FAIL() << "a file in a missing folder was opened";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("/nonexistent-folder/x.mp4"));
  }
  H264Config config;
  config.crf = 60;
  EXPECT_THROW(H264Writer(path, 25.0, config), InputError);
  config = {};
  config.preset = "warp";
  H264Writer odd_preset(path, 25.0, config);
  EXPECT_THROW(odd_preset.Write(TestFrame(0)), InputError);
  EXPECT_THROW(H264Writer(path, 0.0), InputError);
}

}  // namespace
}  // namespace tgrsim::harness
