#pragma once
// Shared pieces of the render tests: an inline scene with known geometry, a pinhole projection
// from the camera intrinsics, pixel classifiers and a libavformat probe of a video file.

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "core/types.h"
#include "render/image.h"

namespace teletwin::render::test {

// temporary files (core/atomic_file.h: hidden, ending in .tmp) left in the folder of path
inline int TemporariesNextTo(const std::string& path) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    n += e.path().extension() == ".tmp";
  return n;
}

// a red sphere at (0.3, 0, 0.7), a blue sphere on a slide joint along x at (-0.3, 0, 0.3) and a
// camera at (0, -2, 0.5) looking along +y with x to the right and z up, fovy 45 deg; no floor,
// no skybox, so the background is the clear colour
inline const char* kSceneXml = R"(
<mujoco model="render_test">
  <option timestep="0.002" gravity="0 0 0"/>
  <visual><global offwidth="32" offheight="24"/></visual>
  <worldbody>
    <camera name="front" pos="0 -2 0.5" xyaxes="1 0 0 0 0 1" fovy="45"/>
    <body name="target" pos="0.3 0 0.7">
      <geom name="red" type="sphere" size="0.05" rgba="1 0 0 1"/>
    </body>
    <body name="slider" pos="-0.3 0 0.3">
      <joint name="slide" type="slide" axis="1 0 0"/>
      <geom name="blue" type="sphere" size="0.05" rgba="0 0 1 1"/>
    </body>
  </worldbody>
</mujoco>)";

inline const Vec3 kRedCentre_World_m{0.3, 0.0, 0.7};
inline const Vec3 kBlueCentre_World_m{-0.3, 0.0, 0.3};
inline const Vec3 kFrontCam_World_m{0.0, -2.0, 0.5};
// columns: camera x (right) = world x, camera y (up) = world z, camera z = world -y
inline Mat3 FrontCamRotation() {
  Mat3 R;
  R.col(0) = Vec3::UnitX();
  R.col(1) = Vec3::UnitZ();
  R.col(2) = -Vec3::UnitY();
  return R;
}
constexpr double kFrontFovy_rad = 45.0 * kDegToRad;

// continuous pixel coordinates (u right, v down; pixel (i, j) covers [i, i+1) x [j, j+1)) of a
// world point seen by a pinhole camera with square pixels: f = (H / 2) / tan(fovy / 2)
struct Pixel {
  double u;
  double v;
};
inline Pixel Project(const Vec3& p_World, const Vec3& p_World_cam, const Mat3& R_World_cam,
                     double fovy_rad, int width, int height) {
  const Vec3 p_cam = R_World_cam.transpose() * (p_World - p_World_cam);
  const double depth = -p_cam.z();  // the camera looks along -z
  const double f = 0.5 * height / std::tan(0.5 * fovy_rad);
  return {0.5 * width + f * p_cam.x() / depth, 0.5 * height - f * p_cam.y() / depth};
}

// the mean (u, v) of pixels accepted by `is`, in continuous coordinates; count = 0 if none
struct Blob {
  double u = 0;
  double v = 0;
  int count = 0;
};
template <class Pred>
Blob FindBlob(const Image& im, Pred is) {
  Blob b;
  double su = 0, sv = 0;
  for (int y = 0; y < im.height; ++y) {
    for (int x = 0; x < im.width; ++x) {
      const uint8_t* p = im.At(x, y);
      if (is(p[0], p[1], p[2])) {
        su += x + 0.5;
        sv += y + 0.5;
        ++b.count;
      }
    }
  }
  if (b.count) {
    b.u = su / b.count;
    b.v = sv / b.count;
  }
  return b;
}

// lit colours keep their dominant channel well above the others; the margin allows for shading
constexpr int kDominanceMargin = 60;
inline bool IsRed(int r, int g, int b) { return r > g + kDominanceMargin && r > b + kDominanceMargin; }
inline bool IsGreen(int r, int g, int b) { return g > r + kDominanceMargin && g > b + kDominanceMargin; }
inline bool IsBlue(int r, int g, int b) { return b > r + kDominanceMargin && b > g + kDominanceMargin; }
inline bool IsYellowish(int r, int g, int b) { return r > b + kDominanceMargin && g > b + kDominanceMargin; }

// what libavformat reads back from a video file
struct VideoProbe {
  bool opened = false;
  std::string codec;       // codec name, e.g. "h264"
  int width = 0;
  int height = 0;
  int fps_num = 0;         // average frame rate
  int fps_den = 1;
  int64_t packets = 0;     // video packets = frames (no B-frame reordering changes the count)
  int64_t decoded = 0;     // frames the decoder returned
  int64_t last_pts = -1;   // pts of the last packet, in 1/fps units
  std::string pix_fmt;
};
VideoProbe ProbeVideo(const std::string& path);

// the whole file as bytes ("" if it does not exist)
std::string ReadFileBytes(const std::string& path);

// a fresh directory under the build tree for the outputs of one test
std::string TestOutputDir(const std::string& name);

}  // namespace teletwin::render::test
