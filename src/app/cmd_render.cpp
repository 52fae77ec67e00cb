// `teletwin render TRAJECTORY_LOG --video FILE.mp4 [--camera NAME ...] [--size WxH] [--fps N]
//  [--quality fast|full] [--frame T FILE.png ...]`: redraws a recorded trial. Without options it
// uses the video settings recorded in the result.json beside the log, so the video comes out
// frame for frame the same as the one the run wrote.

#include <filesystem>
#include <fstream>
#include <iostream>

#include "command.h"
#include "video_args.h"

namespace teletwin::app {
namespace {
namespace fs = std::filesystem;

int RunRender(const std::vector<std::string>& args) {
  std::vector<std::string> argv = args;
  const std::vector<StillRequest> stills = TakeFrames(argv);
  Args a(argv, VideoValueOptions(), {}, {"--camera"});
  if (a.Positional().size() != 1) throw UsageError("expected one TRAJECTORY_LOG (a trajectory.csv)");
  const std::string log = a.Positional()[0];
  const std::string video = VideoPath(a);
  if (video.empty() && stills.empty()) throw UsageError("nothing to render: give --video FILE.mp4 and/or --frame T FILE.png");
  // the settings the run used, when its result.json is beside the log
  VideoSettings s;
  ReadRecordedVideoSettings((fs::path(log).parent_path() / "result.json").string(), s);
  ApplyVideoArgs(a, s);
  const nlohmann::json info = RenderTrajectory(log, s, video, stills);
  for (const auto& v : info["videos"])
    std::cout << v["path"].get<std::string>() << ": " << v["frames"] << " frames, " << s.width << "x" << s.height << " at "
              << s.fps << " fps (" << info["gl_renderer"].get<std::string>() << ")\n";
  for (const auto& p : info["stills"]) std::cout << p.get<std::string>() << "\n";
  return 0;
}

const CommandRegistrar kRender({"render", "render a recorded trial (trajectory.csv) to video or stills",
                                "teletwin render TRAJECTORY_LOG [--video FILE.mp4] [--camera NAME ...] [--size WxH] [--fps N]\n"
                                "             [--quality fast|full] [--frame T FILE.png ...]",
                                RunRender});

}  // namespace
}  // namespace teletwin::app
