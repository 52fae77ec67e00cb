#include "render/frame_scheduler.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace teletwin::render {

FrameScheduler::FrameScheduler(double fps, double timestep_s) : fps_(fps), timestep_s_(timestep_s) {
  if (!(fps > 0) || !std::isfinite(fps)) {
    throw std::invalid_argument("frame scheduler: fps must be positive, got " + std::to_string(fps));
  }
  if (!(timestep_s > 0) || !std::isfinite(timestep_s)) {
    throw std::invalid_argument("frame scheduler: timestep must be positive, got " +
                                std::to_string(timestep_s));
  }
}

int FrameScheduler::FramesDue(double sim_time_s) {
  // frame k is due once sim_time >= k / fps (minus the rounding tolerance)
  const double t = sim_time_s + kTickTolerance * timestep_s_;
  int due = 0;
  while (FrameTime(next_frame_) <= t) {
    ++next_frame_;
    ++due;
  }
  return due;
}

int64_t FrameScheduler::TickOfFrame(int64_t k, double fps, double timestep_s) {
  const double ticks = static_cast<double>(k) / (fps * timestep_s);
  return static_cast<int64_t>(std::ceil(ticks - kTickTolerance));
}

}  // namespace teletwin::render
