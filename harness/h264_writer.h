#pragma once

// An H.264 video file written through FFmpeg's libraries (libavcodec's libx264 encoder, the MP4
// muxer), with the encoder's speed and quality chosen here: OpenCV's VideoWriter takes neither.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace tgrsim::harness {

// How the encoder trades speed for size (x264's own names and scales).
struct H264Config {
  std::string preset{"superfast"};  // x264 preset: ultrafast .. placebo
  int crf{26};                      // constant rate factor 0..51: lower is better and larger
  int threads{1};                   // encoder threads (1: the frames' worker thread alone)

  // Throws InputError naming a crf outside 0..51, an empty preset or threads below 1.
  void ValidateOrThrow() const;
};

// Writes BGR frames of one size as an H.264 MP4 file. Opened on the first frame; Close() finishes
// the file (the destructor closes without reporting errors). One per file.
class H264Writer {
 public:
  H264Writer(std::filesystem::path path, double fps, const H264Config& config = {});
  ~H264Writer();
  H264Writer(const H264Writer&) = delete;
  H264Writer& operator=(const H264Writer&) = delete;

  // Appends a CV_8UC3 BGR frame of even width and height, the first frame's size. Throws
  // InputError naming the file when the encoder or the file refuses it.
  void Write(const cv::Mat& bgr);
  // Flushes the encoder and writes the file's index; throws InputError naming the file on failure.
  void Close();

 private:
  struct State;
  void Open(int width_px, int height_px);
  void Drain();  // writes the packets the encoder has ready

  std::filesystem::path path_;
  double fps_;
  H264Config config_;
  std::unique_ptr<State> state_;
  int64_t frames_{0};
};

}  // namespace tgrsim::harness
