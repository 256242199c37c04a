#include "harness/h264_writer.h"

#include <cstring>
#include <mutex>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libavutil/rational.h>
}

#include "common/input_error.h"

namespace tgrsim::harness {

namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof(text));
  return text;
}

const AVCodec* FindEncoder() {
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  return codec != nullptr ? codec : avcodec_find_encoder(AV_CODEC_ID_H264);
}

}  // namespace

void H264Config::ValidateOrThrow() const {
  if (preset.empty()) throw FieldError(preset, "H.264 preset must not be empty");
  if (crf < 0 || crf > 51) throw FieldError(crf, "H.264 crf must lie in 0..51, got " + std::to_string(crf));
  if (threads < 1) throw FieldError(threads, "H.264 threads must be at least 1, got " + std::to_string(threads));
}

// FFmpeg's objects, each freed by its own function.
struct H264Writer::State {
  AVFormatContext* format{nullptr};
  AVCodecContext* codec{nullptr};
  AVStream* stream{nullptr};
  AVFrame* frame{nullptr};
  AVPacket* packet{nullptr};
  bool file_open{false};
  cv::Size size;
  cv::Mat yuv;  // I420: the Y plane, then U, then V

  ~State() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr && file_open) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

H264Writer::H264Writer(std::filesystem::path path, double fps, const H264Config& config)
    : path_(std::move(path)), fps_(fps), config_(config) {
  config_.ValidateOrThrow();
  if (!(fps_ > 0.0)) throw InputError(path_.string() + ": video frame rate must be positive, got " + ShortestText(fps_));
}

H264Writer::~H264Writer() {
  if (state_) {
    try {
      Close();
    } catch (const InputError&) {  // NOLINT(bugprone-empty-catch): a destructor reports nothing
    }
  }
}

void H264Writer::Open(int width_px, int height_px) {
  const std::string name = path_.string();
  auto fail = [&](const std::string& what, int code) {
    throw InputError(name + ": " + what + (code != 0 ? " (" + AvError(code) + ")" : ""));
  };
  static std::once_flag quiet;  // libx264 prints its statistics at every close otherwise
  std::call_once(quiet, [] {
    if (av_log_get_level() > AV_LOG_ERROR) av_log_set_level(AV_LOG_ERROR);
  });
  auto state = std::make_unique<State>();
  const AVCodec* encoder = FindEncoder();
  if (encoder == nullptr) fail("this FFmpeg has no H.264 encoder (libx264)", 0);
  int code = avformat_alloc_output_context2(&state->format, nullptr, "mp4", name.c_str());
  if (code < 0 || state->format == nullptr) fail("cannot set up an MP4 file", code);
  state->codec = avcodec_alloc_context3(encoder);
  state->frame = av_frame_alloc();
  state->packet = av_packet_alloc();
  if (state->codec == nullptr || state->frame == nullptr || state->packet == nullptr) fail("out of memory", 0);
  AVCodecContext& c = *state->codec;
  c.width = width_px;
  c.height = height_px;
  c.pix_fmt = AV_PIX_FMT_YUV420P;
  c.framerate = av_d2q(fps_, 100000);
  c.time_base = av_inv_q(c.framerate);
  c.thread_count = config_.threads;
  if ((state->format->oformat->flags & AVFMT_GLOBALHEADER) != 0) c.flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (std::strcmp(encoder->name, "libx264") == 0) {
    if ((code = av_opt_set(c.priv_data, "preset", config_.preset.c_str(), 0)) < 0) {
      fail("libx264 refuses preset '" + config_.preset + "'", code);
    }
    if ((code = av_opt_set_int(c.priv_data, "crf", config_.crf, 0)) < 0) fail("libx264 refuses crf", code);
  }
  if ((code = avcodec_open2(&c, encoder, nullptr)) < 0) fail("cannot open the H.264 encoder", code);
  state->stream = avformat_new_stream(state->format, nullptr);
  if (state->stream == nullptr) fail("cannot add a video stream", 0);
  state->stream->time_base = c.time_base;
  if ((code = avcodec_parameters_from_context(state->stream->codecpar, &c)) < 0) fail("cannot describe the stream", code);
  if ((code = avio_open(&state->format->pb, name.c_str(), AVIO_FLAG_WRITE)) < 0) fail("cannot be written", code);
  state->file_open = true;
  if ((code = avformat_write_header(state->format, nullptr)) < 0) fail("cannot write the MP4 header", code);
  state->frame->format = c.pix_fmt;
  state->frame->width = width_px;
  state->frame->height = height_px;
  if ((code = av_frame_get_buffer(state->frame, 0)) < 0) fail("out of memory for a frame", code);
  state->size = cv::Size(width_px, height_px);
  state_ = std::move(state);
}

void H264Writer::Write(const cv::Mat& bgr) {
  if (bgr.type() != CV_8UC3 || bgr.cols % 2 != 0 || bgr.rows % 2 != 0 || bgr.empty()) {
    throw InputError(path_.string() + ": H.264 frames are BGR images of even width and height, got " + std::to_string(bgr.cols) +
                     " x " + std::to_string(bgr.rows) + " of type " + std::to_string(bgr.type()));
  }
  if (!state_) Open(bgr.cols, bgr.rows);
  if (bgr.size() != state_->size) {
    throw InputError(path_.string() + ": a frame of " + std::to_string(bgr.cols) + " x " + std::to_string(bgr.rows) +
                     " after frames of " + std::to_string(state_->size.width) + " x " + std::to_string(state_->size.height));
  }
  cv::cvtColor(bgr, state_->yuv, cv::COLOR_BGR2YUV_I420);
  AVFrame& frame = *state_->frame;
  int code = av_frame_make_writable(&frame);
  if (code < 0) throw InputError(path_.string() + ": out of memory for a frame (" + AvError(code) + ")");
  const int w = bgr.cols;
  const int h = bgr.rows;
  const uint8_t* plane = state_->yuv.ptr<uint8_t>();
  const int widths[3] = {w, w / 2, w / 2};
  const int heights[3] = {h, h / 2, h / 2};
  for (int p = 0; p < 3; ++p) {
    for (int row = 0; row < heights[p]; ++row) {
      std::memcpy(frame.data[p] + static_cast<ptrdiff_t>(row) * frame.linesize[p], plane, static_cast<size_t>(widths[p]));
      plane += widths[p];
    }
  }
  frame.pts = frames_++;
  if ((code = avcodec_send_frame(state_->codec, &frame)) < 0) {
    throw InputError(path_.string() + ": the H.264 encoder refuses a frame (" + AvError(code) + ")");
  }
  Drain();
}

void H264Writer::Drain() {
  State& s = *state_;
  for (;;) {
    const int code = avcodec_receive_packet(s.codec, s.packet);
    if (code == AVERROR(EAGAIN) || code == AVERROR_EOF) return;
    if (code < 0) throw InputError(path_.string() + ": H.264 encoding failed (" + AvError(code) + ")");
    // every frame lasts one frame period; without it the muxer gives the last frame no time and
    // readers drop it
    if (s.packet->duration == 0) s.packet->duration = 1;
    av_packet_rescale_ts(s.packet, s.codec->time_base, s.stream->time_base);
    s.packet->stream_index = s.stream->index;
    const int written = av_interleaved_write_frame(s.format, s.packet);  // takes the packet's data
    if (written < 0) throw InputError(path_.string() + ": cannot be written (" + AvError(written) + ")");
  }
}

void H264Writer::Close() {
  if (!state_) return;
  struct Release {  // the encoder and the file are let go however Close ends
    std::unique_ptr<State>& state;
    ~Release() { state.reset(); }
  } release{state_};
  int code = avcodec_send_frame(state_->codec, nullptr);  // flush the delayed frames
  if (code < 0) throw InputError(path_.string() + ": the H.264 encoder cannot flush (" + AvError(code) + ")");
  Drain();
  if ((code = av_write_trailer(state_->format)) < 0) {
    throw InputError(path_.string() + ": cannot finish the MP4 file (" + AvError(code) + ")");
  }
  state_->file_open = false;
  if ((code = avio_closep(&state_->format->pb)) < 0) {
    throw InputError(path_.string() + ": cannot be written (" + AvError(code) + ")");
  }
}

}  // namespace tgrsim::harness
