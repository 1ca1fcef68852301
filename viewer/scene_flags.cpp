#include "viewer/scene_flags.h"

#include <cmath>

#include "base/user_error.h"

namespace modescope {

void AddSceneFlags(cxxopts::Options& opts, SceneFlags& f, const std::string& fps_flag) {
  opts.add_options()
      ("frame-step", "frame ids per step (0: found from each file, the common step of its frame ids)",
       cxxopts::value(f.frame_step)->default_value("0"))
      (fps_flag, "steps per second of the data (ETH/UCY: 2.5, one step every 0.4 s)", cxxopts::value(f.fps)->default_value("2.5"));
}

SceneOptions SceneOptionsOf(const SceneFlags& f) {
  CheckUser(f.frame_step >= 0, "--frame-step: expected 0 (from the data) or a positive number of frame ids");
  CheckUser(std::isfinite(f.fps) && f.fps > 0 && f.fps <= 1000, "--fps/--data-fps: expected the data's steps per second in (0, 1000]");
  SceneOptions o;
  o.frame_step = f.frame_step;
  o.step_s = 1.0 / f.fps;
  return o;
}

}  // namespace modescope
