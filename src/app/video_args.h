#pragma once
// The rendering options shared by `teletwin run` and `teletwin render`: --video FILE.mp4,
// --camera NAME (repeatable), --size WxH, --fps N, --quality fast|full, --frame T FILE.png
// (repeatable; two values, so it is taken out of argv before the other options are parsed).

#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "args.h"
#include "render/video_encoder.h"
#include "scenario/video_capture.h"

namespace teletwin::app {

// a file name option must end in `ext` (what is written is that format, whatever the name says)
inline void CheckExtension(const std::string& option, const std::string& path, const std::string& ext) {
  const std::string name = std::filesystem::path(path).filename().string();
  if (name.size() <= ext.size() || name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
    throw UsageError(option + " '" + path + "': the file name must end in " + ext + " (teletwin writes " +
                     (ext == ".png" ? "PNG images" : "H.264 in MP4") + ")");
}

// removes every "--frame T FILE" from argv and returns the stills
inline std::vector<StillRequest> TakeFrames(std::vector<std::string>& argv) {
  std::vector<StillRequest> stills;
  for (size_t i = 0; i < argv.size();) {
    if (argv[i] != "--frame") {
      ++i;
      continue;
    }
    if (i + 2 >= argv.size()) throw UsageError("--frame needs a time in seconds and a .png file");
    const std::string& text = argv[i + 1];
    double t = -1;
    const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), t);
    if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(t) || !(t >= 0))
      throw UsageError("--frame time must be a finite number of seconds >= 0, got '" + text + "'");
    CheckExtension("--frame", argv[i + 2], ".png");
    stills.push_back({t, argv[i + 2]});
    argv.erase(argv.begin() + static_cast<long>(i), argv.begin() + static_cast<long>(i) + 3);
  }
  return stills;
}

// --video must name an .mp4
inline std::string VideoPath(const Args& a) {
  const std::string video = a.ValueOr("--video", "");
  if (a.Value("--video")) CheckExtension("--video", video, ".mp4");
  return video;
}

// the value options and repeated options the rendering flags add
inline std::set<std::string> VideoValueOptions() { return {"--video", "--size", "--fps", "--quality"}; }

// "WxH" of an option (--size, --view-size): even whole numbers in 16..kMaxVideoSidePx, no sign, no
// overflow (4294967936 is not 640); throws UsageError naming the option and the text
inline void ParseSize(const std::string& option, const std::string& text, int* width, int* height) {
  int w = 0, h = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, w);
  bool ok = ec == std::errc() && p != b && p < e && (*p == 'x' || *p == 'X');
  if (ok) {
    const char* q = p + 1;
    auto [p2, ec2] = std::from_chars(q, e, h);
    ok = ec2 == std::errc() && p2 == e && p2 != q;
  }
  if (!ok || w < 16 || h < 16 || w > render::kMaxVideoSidePx || h > render::kMaxVideoSidePx || w % 2 || h % 2)
    throw UsageError(option + " needs WxH with even whole numbers in 16.." + std::to_string(render::kMaxVideoSidePx) +
                     ", e.g. 1280x720; got '" + text + "'");
  *width = w;
  *height = h;
}

// applies --camera/--size/--fps/--quality to settings
inline void ApplyVideoArgs(const Args& a, VideoSettings& s) {
  if (auto cams = a.All("--camera"); !cams.empty()) s.cameras = cams;
  if (auto size = a.Value("--size")) ParseSize("--size", *size, &s.width, &s.height);
  if (auto fps = a.Int("--fps")) {
    if (*fps < 1 || *fps > render::kMaxVideoFps)
      throw UsageError("--fps must be in 1.." + std::to_string(render::kMaxVideoFps) + ", got " + std::to_string(*fps));
    s.fps = static_cast<int>(*fps);
  }
  if (auto q = a.Value("--quality")) {
    if (*q != "fast" && *q != "full") throw UsageError("--quality is fast or full, got '" + *q + "'");
    s.quality = *q;
  }
}

}  // namespace teletwin::app
