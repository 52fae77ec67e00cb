#include "render/video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/cpu.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstring>
#include <stdexcept>

#include "render/render_error.h"

namespace teletwin::render {
namespace {

std::string AvErrorText(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(err, buf, sizeof(buf));
  return buf;
}

// the row padding of the input planes (beyond width, up to linesize) is zeroed so that no SIMD
// over-read can ever see stale heap contents
void ZeroFrameBuffers(AVFrame* frame) {
  for (AVBufferRef* buf : frame->buf) {
    if (buf) std::memset(buf->data, 0, buf->size);
  }
}

// x264's AVX-512 code paths made the output depend on stale heap memory here (same frames,
// different files once Mesa's llvmpipe threads had run; asm=0 or asm capped at AVX2 gave the
// same bytes every time, and SSE4.2 and AVX2 gave identical files). The x264 instruction set is
// therefore capped at AVX2, intersected with what this CPU has (x264 capability names).
std::string X264AsmCaps() {
  const int f = av_get_cpu_flags();
  const int avx2 = AV_CPU_FLAG_AVX2 | AV_CPU_FLAG_FMA3 | AV_CPU_FLAG_BMI2 | AV_CPU_FLAG_AVX;
  if ((f & avx2) == avx2) return "AVX2";
  if (f & AV_CPU_FLAG_AVX) return "AVX";
  if (f & AV_CPU_FLAG_SSE42) return "SSE4.2";
  if (f & AV_CPU_FLAG_SSE4) return "SSE4";
  if (f & AV_CPU_FLAG_SSSE3) return "SSSE3";
  if (f & AV_CPU_FLAG_SSE3) return "SSE3";
  if (f & AV_CPU_FLAG_SSE2) return "SSE2";
  if (f & AV_CPU_FLAG_MMXEXT) return "MMX2";
  return "";  // not x86: x264's own detection
}

}  // namespace

VideoEncoder::VideoEncoder(const VideoEncoderOptions& options) : options_(options) {
  const std::string& path = options.path;
  if (path.empty()) throw RenderError("video: output path is empty");
  if (options.width <= 0 || options.height <= 0 || options.width % 2 || options.height % 2) {
    throw RenderError("video '" + path + "': size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) +
                      " is invalid; H.264 yuv420p needs positive even width and height");
  }
  if (options.width > kMaxVideoSidePx || options.height > kMaxVideoSidePx)
    throw RenderError("video '" + path + "': size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                      " is beyond " + std::to_string(kMaxVideoSidePx) + " px a side");
  if (options.fps <= 0 || options.fps > kMaxVideoFps)
    throw RenderError("video '" + path + "': fps must be in 1.." + std::to_string(kMaxVideoFps) + ", got " + std::to_string(options.fps));
  const long long blocks = static_cast<long long>((options.width + 15) / 16) * ((options.height + 15) / 16) * options.fps;
  if (blocks > kMaxMacroblocksPerSecond)
    throw RenderError("video '" + path + "': " + std::to_string(options.width) + "x" + std::to_string(options.height) + " at " +
                      std::to_string(options.fps) + " fps is " + std::to_string(blocks) +
                      " macroblocks per second, beyond H.264 level 6.2's " + std::to_string(kMaxMacroblocksPerSecond) +
                      "; lower the size or the frame rate");
  if (options.threads <= 0) throw RenderError("video '" + path + "': threads must be positive");
  // libav opens the temporary file by name (avio_open); AtomicFile removes it unless committed
  try {
    file_.emplace(path);
  } catch (const std::runtime_error& e) {
    throw RenderError("video: " + std::string(e.what()));
  }
  const std::string& tmp_path = file_->TemporaryPath();
  // x264's per-file statistics go to stderr at ffmpeg's default INFO level; keep warnings only
  // unless the application chose a level itself
  if (av_log_get_level() == AV_LOG_INFO) av_log_set_level(AV_LOG_WARNING);

  int err = avformat_alloc_output_context2(&fmt_, nullptr, "mp4", tmp_path.c_str());
  if (err < 0 || !fmt_) Fail("cannot create the mp4 muxer", err);
  // no wall-clock metadata, no library version strings
  fmt_->flags |= AVFMT_FLAG_BITEXACT;

  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) Fail("libavcodec has no libx264 encoder (install Debian's libavcodec59 with x264)", 0);
  stream_ = avformat_new_stream(fmt_, nullptr);
  ctx_ = avcodec_alloc_context3(codec);
  if (!stream_ || !ctx_) Fail("out of memory", AVERROR(ENOMEM));
  ctx_->width = options.width;
  ctx_->height = options.height;
  ctx_->time_base = AVRational{1, options.fps};
  ctx_->framerate = AVRational{options.fps, 1};
  ctx_->pix_fmt = AV_PIX_FMT_YUV420P;
  ctx_->gop_size = 2 * options.fps;  // a key frame every 2 s keeps seeking in a browser fast
  ctx_->thread_count = options.threads;
  ctx_->flags |= AV_CODEC_FLAG_BITEXACT;
  if (fmt_->oformat->flags & AVFMT_GLOBALHEADER) ctx_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codec_opts = nullptr;
  av_dict_set(&codec_opts, "preset", options.preset.c_str(), 0);
  av_dict_set(&codec_opts, "crf", std::to_string(options.crf).c_str(), 0);
  // sliced threads off, x264's default deterministic mode kept, SIMD capped (see X264AsmCaps)
  std::string x264_params = "sliced-threads=0";
  if (const std::string caps = X264AsmCaps(); !caps.empty()) x264_params += ":asm=" + caps;
  av_dict_set(&codec_opts, "x264-params", x264_params.c_str(), 0);
  err = avcodec_open2(ctx_, codec, &codec_opts);
  av_dict_free(&codec_opts);
  if (err < 0) Fail("cannot open libx264 (preset '" + options.preset + "')", err);
  err = avcodec_parameters_from_context(stream_->codecpar, ctx_);
  if (err < 0) Fail("cannot set stream parameters", err);
  stream_->time_base = ctx_->time_base;
  stream_->avg_frame_rate = ctx_->framerate;
  stream_->r_frame_rate = ctx_->framerate;

  err = avio_open(&fmt_->pb, tmp_path.c_str(), AVIO_FLAG_WRITE);
  if (err < 0) Fail("cannot open '" + tmp_path + "' for writing", err);
  AVDictionary* mux_opts = nullptr;
  av_dict_set(&mux_opts, "movflags", "+faststart", 0);
  err = avformat_write_header(fmt_, &mux_opts);
  av_dict_free(&mux_opts);
  if (err < 0) Fail("cannot write the mp4 header", err);
  header_written_ = true;

  frame_ = av_frame_alloc();
  packet_ = av_packet_alloc();
  if (!frame_ || !packet_) Fail("out of memory", AVERROR(ENOMEM));
  frame_->format = AV_PIX_FMT_YUV420P;
  frame_->width = options.width;
  frame_->height = options.height;
  err = av_frame_get_buffer(frame_, 0);
  if (err < 0) Fail("cannot allocate a frame", err);
  ZeroFrameBuffers(frame_);
  // bit-exact, accurately rounded conversion: the same on every CPU
  sws_ = sws_getContext(options.width, options.height, AV_PIX_FMT_RGB24, options.width, options.height,
                        AV_PIX_FMT_YUV420P, SWS_BILINEAR | SWS_BITEXACT | SWS_ACCURATE_RND,
                        nullptr, nullptr, nullptr);
  if (!sws_) Fail("cannot create the RGB -> YUV420P converter", 0);
  constexpr int kRowAlign = 64, kTailPadding = 64;
  staging_stride_ = (options.width * 3 + kRowAlign - 1) / kRowAlign * kRowAlign;
  staging_.assign(static_cast<size_t>(staging_stride_) * options.height + kTailPadding, 0);
}

VideoEncoder::~VideoEncoder() {
  if (!closed_) {
    Free();
    file_.reset();  // removes the temporary file
  }
}

void VideoEncoder::Free() {
  sws_freeContext(sws_);
  sws_ = nullptr;
  av_frame_free(&frame_);
  av_packet_free(&packet_);
  avcodec_free_context(&ctx_);
  if (fmt_) {
    if (fmt_->pb) avio_closep(&fmt_->pb);
    avformat_free_context(fmt_);
    fmt_ = nullptr;
  }
}

void VideoEncoder::Fail(const std::string& what, int av_error) {
  std::string msg = "video '" + options_.path + "': " + what;
  if (av_error < 0) msg += ": " + AvErrorText(av_error);
  Free();
  file_.reset();   // removes the temporary file
  closed_ = true;  // nothing left to clean up
  throw RenderError(msg);
}

void VideoEncoder::Push(const Image& frame) {
  if (closed_) throw RenderError("video '" + options_.path + "': Push after Close");
  if (frame.width != options_.width || frame.height != options_.height) {
    Fail("frame " + std::to_string(frames_) + " is " + std::to_string(frame.width) + "x" +
             std::to_string(frame.height) + ", the video is " + std::to_string(options_.width) + "x" +
             std::to_string(options_.height),
         0);
  }
  const uint8_t* before = frame_->data[0];
  int err = av_frame_make_writable(frame_);
  if (err < 0) Fail("cannot make the frame writable", err);
  if (frame_->data[0] != before) ZeroFrameBuffers(frame_);
  // swscale's SIMD reads up to 16 bytes past a row (valgrind: past the end of the image), so
  // the input goes through a padded staging buffer whose padding is always zero
  for (int y = 0; y < frame.height; ++y) {
    std::memcpy(staging_.data() + static_cast<size_t>(y) * staging_stride_, frame.At(0, y),
                static_cast<size_t>(frame.width) * 3);
  }
  const uint8_t* src[1] = {staging_.data()};
  const int stride[1] = {staging_stride_};
  sws_scale(sws_, src, stride, 0, frame.height, frame_->data, frame_->linesize);
  frame_->pts = frames_;  // exact timestamps: pts = frame index in time base 1/fps
  Encode(frame_);
  ++frames_;
}

void VideoEncoder::Encode(AVFrame* frame) {
  int err = avcodec_send_frame(ctx_, frame);
  if (err < 0) Fail("encoding frame " + std::to_string(frames_) + " failed", err);
  while (true) {
    err = avcodec_receive_packet(ctx_, packet_);
    if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) return;
    if (err < 0) Fail("encoding failed", err);
    av_packet_rescale_ts(packet_, ctx_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    err = av_interleaved_write_frame(fmt_, packet_);
    if (err < 0) Fail("cannot write to '" + file_->TemporaryPath() + "'", err);
  }
}

void VideoEncoder::Close() {
  if (closed_) return;
  Encode(nullptr);
  int err = av_write_trailer(fmt_);
  if (err < 0) Fail("cannot finish the mp4 (faststart rewrite)", err);
  err = avio_closep(&fmt_->pb);
  if (err < 0) Fail("cannot close '" + file_->TemporaryPath() + "'", err);
  Free();
  closed_ = true;
  // fsync, rename over the target, fsync the folder (the temporary is removed on failure)
  try {
    file_->Commit();
  } catch (const std::runtime_error& e) {
    file_.reset();
    throw RenderError("video: " + std::string(e.what()));
  }
  file_.reset();
}

// ---------------------------------------------------------------------------------------------

AsyncVideoEncoder::AsyncVideoEncoder(const VideoEncoderOptions& options, int queue_depth)
    : encoder_(options) {
  if (queue_depth < 1) throw RenderError("video '" + options.path + "': queue depth must be >= 1");
  slots_.resize(queue_depth);
  for (int i = 0; i < queue_depth; ++i) {
    slots_[i].image.Resize(options.width, options.height);
    free_.push_back(i);
  }
  queued_.reserve(queue_depth);
  thread_ = std::thread([this] { Run(); });
}

AsyncVideoEncoder::~AsyncVideoEncoder() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void AsyncVideoEncoder::Push(const Image& frame, int repeat) {
  if (repeat <= 0) return;
  const auto& o = encoder_.options();
  if (frame.width != o.width || frame.height != o.height) {
    throw RenderError("video '" + o.path + "': frame is " + std::to_string(frame.width) + "x" +
                      std::to_string(frame.height) + ", the video is " + std::to_string(o.width) +
                      "x" + std::to_string(o.height));
  }
  int slot;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return !free_.empty() || error_ || stop_; });
    if (error_) std::rethrow_exception(error_);
    if (stop_) throw RenderError("video '" + o.path + "': Push after Close");
    slot = free_.back();
    free_.pop_back();
  }
  // the copy happens outside the lock; the slot belongs to this thread until queued
  std::memcpy(slots_[slot].image.rgb.data(), frame.rgb.data(), frame.rgb.size());
  slots_[slot].repeat = repeat;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // queued_ holds at most queue_depth entries: compact when the consumed head is long
    if (queued_head_ > 0 && queued_head_ == queued_.size()) {
      queued_.clear();
      queued_head_ = 0;
    }
    if (queued_.size() == queued_.capacity()) {
      queued_.erase(queued_.begin(), queued_.begin() + static_cast<long>(queued_head_));
      queued_head_ = 0;
    }
    queued_.push_back(slot);
    frames_ += repeat;
  }
  cv_.notify_all();
}

void AsyncVideoEncoder::Run() {
  while (true) {
    int slot;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      cv_.wait(lock, [&] { return queued_head_ < queued_.size() || stop_; });
      if (queued_head_ == queued_.size()) return;  // stop requested and queue drained
      slot = queued_[queued_head_++];
    }
    try {
      for (int r = 0; r < slots_[slot].repeat; ++r) encoder_.Push(slots_[slot].image);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      free_.push_back(slot);
      cv_.notify_all();
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      free_.push_back(slot);
    }
    cv_.notify_all();
  }
}

void AsyncVideoEncoder::Close() {
  if (closed_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
  closed_ = true;
  if (error_) std::rethrow_exception(error_);
  encoder_.Close();
}

int64_t AsyncVideoEncoder::frames() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_;
}

}  // namespace teletwin::render
