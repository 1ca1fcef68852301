#pragma once
// How a trajectory file's frame ids become steps and seconds, as options shared
// by the commands that read scenes: --frame-step (0: found from each file) and
// --fps (steps per second of the data; 2.5 for ETH/UCY's 0.4 s steps). Speeds,
// times and the audit's rates follow --fps; the network works in steps.
#include <cxxopts.hpp>
#include <string>

#include "model/data/scene.h"

namespace modescope {

struct SceneFlags {
  int frame_step = 0;
  double fps = 2.5;
};

// `fps_flag` names the steps-per-second option: "fps", or "data-fps" in `render`,
// `video` and `sheet`, where --fps is the video's frame rate.
void AddSceneFlags(cxxopts::Options& opts, SceneFlags& flags, const std::string& fps_flag = "fps");
// Checks the values (UserError naming the option) and gives the scene options.
SceneOptions SceneOptionsOf(const SceneFlags& flags);

}  // namespace modescope
