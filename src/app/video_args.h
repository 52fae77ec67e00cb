#pragma once
// The rendering options shared by `teletwin run` and `teletwin render`: --video FILE.mp4,
// --camera NAME (repeatable), --size WxH, --fps N, --quality fast|full, --frame T FILE.png
// (repeatable; two values, so it is taken out of argv before the other options are parsed).

#include <string>
#include <vector>

#include "args.h"
#include "scenario/video_capture.h"

namespace teletwin::app {

// removes every "--frame T FILE" from argv and returns the stills
inline std::vector<StillRequest> TakeFrames(std::vector<std::string>& argv) {
  std::vector<StillRequest> stills;
  for (size_t i = 0; i < argv.size();) {
    if (argv[i] != "--frame") {
      ++i;
      continue;
    }
    if (i + 2 >= argv.size()) throw UsageError("--frame needs a time in seconds and a .png file");
    char* end = nullptr;
    const double t = std::strtod(argv[i + 1].c_str(), &end);
    if (end == argv[i + 1].c_str() || *end || !(t >= 0))
      throw UsageError("--frame time must be a number of seconds >= 0, got '" + argv[i + 1] + "'");
    stills.push_back({t, argv[i + 2]});
    argv.erase(argv.begin() + static_cast<long>(i), argv.begin() + static_cast<long>(i) + 3);
  }
  return stills;
}

// the value options and repeated options the rendering flags add
inline std::set<std::string> VideoValueOptions() { return {"--video", "--size", "--fps", "--quality"}; }

// applies --camera/--size/--fps/--quality to settings
inline void ApplyVideoArgs(const Args& a, VideoSettings& s) {
  if (auto cams = a.All("--camera"); !cams.empty()) s.cameras = cams;
  if (auto size = a.Value("--size")) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    if (std::sscanf(size->c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
        w % 2 || h % 2)
      throw UsageError("--size needs WxH with even numbers >= 16, e.g. 1280x720; got '" + *size + "'");
    s.width = w;
    s.height = h;
  }
  if (auto fps = a.Int("--fps")) {
    if (*fps < 1 || *fps > 240) throw UsageError("--fps must be in 1..240, got " + std::to_string(*fps));
    s.fps = static_cast<int>(*fps);
  }
  if (auto q = a.Value("--quality")) {
    if (*q != "fast" && *q != "full") throw UsageError("--quality is fast or full, got '" + *q + "'");
    s.quality = *q;
  }
}

}  // namespace teletwin::app
