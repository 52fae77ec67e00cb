#pragma once
// H.264 video in an MP4 container (libavcodec/libavformat/libswscale, libx264, yuv420p,
// +faststart so browsers play it while it downloads). Frames come at a fixed rate with exact
// timestamps (pts = frame index). The output is deterministic: the same frames give a
// byte-identical file (bitexact muxer and codec flags, no creation_time, fixed x264 thread count).
// The file is encoded to a temporary file in the same folder and fsynced and renamed on Close()
// (core/atomic_file.h), so a reader never sees a partial video.

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/atomic_file.h"
#include "render/image.h"

struct AVFormatContext;
struct AVCodecContext;
struct AVStream;
struct AVFrame;
struct AVPacket;
struct SwsContext;

namespace teletwin::render {

// the limits every video is checked against before anything is allocated (docs/RELIABILITY.md):
// a side of at most 7680 px, 1..240 fps, and a macroblock rate within H.264 level 6.2
// (16,711,680 16x16 blocks per second; libx264 refuses more, and used to be asked again and again)
inline constexpr int kMaxVideoSidePx = 7680;
inline constexpr int kMaxVideoFps = 240;
inline constexpr long long kMaxMacroblocksPerSecond = 16'711'680;

// encoder settings; width and height must be even (yuv420p)
struct VideoEncoderOptions {
  std::string path;                // output .mp4
  int width = 640;                 // pixels, even
  int height = 480;                // pixels, even
  int fps = 30;                    // frames per second (time base 1/fps)
  int crf = 23;                    // x264 constant rate factor (0 lossless .. 51)
  std::string preset = "veryfast"; // x264 preset
  int threads = 1;                 // x264 threads; fixed so the output does not depend on the CPU count
};

// synchronous encoder: Push encodes in the calling thread
class VideoEncoder {
 public:
  // opens libx264 and the temporary output file; throws RenderError naming the file and reason
  explicit VideoEncoder(const VideoEncoderOptions& options);
  // without Close() the temporary file is removed and no video is left behind
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // encodes one frame (width x height, rows top-down); its pts is the number of frames before it
  void Push(const Image& frame);
  // flushes the encoder, writes the index (moved to the front: faststart) and renames the file
  void Close();

  int64_t frames() const { return frames_; }  // frames pushed so far
  const VideoEncoderOptions& options() const { return options_; }

 private:
  void Encode(AVFrame* frame);  // nullptr flushes
  void Free();
  [[noreturn]] void Fail(const std::string& what, int av_error);

  VideoEncoderOptions options_;
  std::optional<AtomicFile> file_;  // the temporary output (libav writes it by name)
  AVFormatContext* fmt_ = nullptr;
  AVCodecContext* ctx_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
  std::vector<uint8_t> staging_;  // padded RGB input of swscale (height x staging_stride_ + pad)
  int staging_stride_ = 0;        // bytes per staging row
  int64_t frames_ = 0;
  bool header_written_ = false;
  bool closed_ = false;
};

// the same encoder on its own thread: Push copies the frame into one of `queue_depth`
// preallocated slots and returns, blocking only when all slots are full; rendering and encoding
// then overlap. An encoder error is rethrown by the next Push or by Close.
class AsyncVideoEncoder {
 public:
  // opens the encoder (errors are thrown here) and starts the encoder thread
  explicit AsyncVideoEncoder(const VideoEncoderOptions& options, int queue_depth = 3);
  // stops the thread; without Close() no video is left behind
  ~AsyncVideoEncoder();
  AsyncVideoEncoder(const AsyncVideoEncoder&) = delete;
  AsyncVideoEncoder& operator=(const AsyncVideoEncoder&) = delete;

  // queues a copy of frame for encoding, `repeat` times (repeated frames share one copy)
  void Push(const Image& frame, int repeat = 1);
  // waits for the queue to drain, then closes the encoder (rename); rethrows an encoder error
  void Close();

  int64_t frames() const;  // frames queued so far

 private:
  struct Slot {
    Image image;
    int repeat = 0;
  };
  void Run();

  VideoEncoder encoder_;
  std::vector<Slot> slots_;
  std::vector<int> free_;    // slot indices ready to be filled
  std::vector<int> queued_;  // FIFO of filled slots (front = oldest)
  size_t queued_head_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool stop_ = false;
  bool closed_ = false;
  std::exception_ptr error_;
  int64_t frames_ = 0;
  std::thread thread_;
};

}  // namespace teletwin::render
