#pragma once
// Pieces of the human operator models of the seed 000 experiment: minimum-jerk submovements
// (Flash & Hogan 1985), their duration by Fitts' law (MacKenzie's form T = a + b log2(D/W + 1)),
// physiological tremor, and the tip path an operator picks past box obstacles (up, over, down).

#include <span>
#include <vector>

#include "core/random.h"
#include "core/types.h"

namespace teletwin::vms {

// minimum-jerk position fraction s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5, tau in [0, 1] (clamped)
double MinimumJerk(double tau);

// one straight minimum-jerk submovement from p0 to p1 during [t0, t0 + duration]
struct Submovement {
  Vec3 p0 = Vec3::Zero(), p1 = Vec3::Zero();
  double t0_s = 0, duration_s = 0;
  Vec3 At(double t_s) const;
  double End() const { return t0_s + duration_s; }
};

// Fitts' law movement time (s) for distance D (m) and target width W (m), Shannon form
double FittsTime(double a_s, double b_s_per_bit, double distance_m, double width_m);

// band-limited tremor: a sum of three sines per axis around f0 with random phases; rms = amplitude
class Tremor {
 public:
  Tremor(double amplitude_m, double frequency_hz, Rng& rng);
  Vec3 At(double t_s) const;

 private:
  double amplitude_m_;
  double f_[3];
  double phase_[3][3];
};

// an obstacle as the operator sees it: an axis-aligned box in world
struct ObstacleBox {
  Vec3 center_m = Vec3::Zero();
  Vec3 half_m = Vec3::Zero();
};

// via points (world, m) the tip takes from `from` to `to`: none when the straight segment keeps
// `clearance_m` from every box, else up to the clearance height above the highest box in the way,
// across, and down (the last point is always `to`)
std::vector<Vec3> TipPath(const Vec3& from, const Vec3& to, std::span<const ObstacleBox> boxes, double clearance_m);

// axis-aligned via points (world, m) of a jogged tip from `from` to `to`: vertical first then
// horizontal when that keeps `clearance_m` from every box; otherwise the safe-height route (to the
// clearance height above the highest box, across, down). split_xy: horizontal moves one axis at a
// time (x first, or y first when that is clear and x first is not). The last point is `to`.
std::vector<Vec3> JogPath(const Vec3& from, const Vec3& to, std::span<const ObstacleBox> boxes, double clearance_m,
                          bool split_xy);

// true when the segment a-b comes within c (per axis) of the box
bool SegmentHitsBox(const Vec3& a, const Vec3& b, const ObstacleBox& box, double c);

}  // namespace teletwin::vms
