#pragma once
// Which simulation ticks produce video frames, from simulation time only (never wall clock).
//
// The frame rule: frame k belongs to time t_k = k / fps and is taken at the first tick whose
// simulation time t >= t_k (tick n has t = n * timestep; tick 0 is the initial state). A tick
// whose time passes several t_k (timestep longer than the frame period) emits that many copies of
// its image, so the video always runs at simulation speed. A tolerance of kTickTolerance
// timesteps absorbs the rounding of d->time += timestep, so rounding never moves a frame to the
// next tick.

#include <cstdint>

namespace teletwin::render {

// fraction of a timestep by which a tick may be early and still count as reaching t_k
inline constexpr double kTickTolerance = 1e-6;

// decides, tick by tick, how many frames are due
class FrameScheduler {
 public:
  // fps in frames per second, timestep in seconds (both > 0); throws std::invalid_argument
  FrameScheduler(double fps, double timestep_s);

  // number of frames due at a tick with simulation time sim_time_s (0, 1, or more when the
  // timestep is longer than the frame period); advances the frame counter by that number
  int FramesDue(double sim_time_s);

  // whether FramesDue(sim_time_s) would return at least one frame (does not advance)
  bool Due(double sim_time_s) const { return FrameTime(next_frame_) <= sim_time_s + kTickTolerance * timestep_s_; }

  // frames emitted so far (index of the next frame)
  int64_t frames_emitted() const { return next_frame_; }
  // time t_k = k / fps of frame k, s
  double FrameTime(int64_t k) const { return static_cast<double>(k) / fps_; }

  // the tick that takes frame k: the smallest n with n * timestep >= k / fps (within tolerance)
  static int64_t TickOfFrame(int64_t k, double fps, double timestep_s);

 private:
  double fps_;
  double timestep_s_;
  int64_t next_frame_ = 0;
};

}  // namespace teletwin::render
