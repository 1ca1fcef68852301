#pragma once
// Windows: 8 observed + 12 predicted consecutive steps of a scene, advancing
// by one step; an agent belongs to a window only if present in all of them.
#include <string>
#include <vector>

#include "model/data/scene.h"

namespace modescope {

struct WindowOptions {
  int obs_steps = 8;
  int pred_steps = 12;
  int min_agents = 2;  // Social GAN rule (count B): windows with fewer agents are dropped
  int Steps() const { return obs_steps + pred_steps; }
  void Check() const;
};

// One window: agents sorted by pedestrian id, positions and offsets laid out
// as [agent][step][xy] in metres.
struct Window {
  std::string scene;       // scene name
  int start_step = 0;
  int start_frame = 0;
  int frame_step = 0;      // frame ids per step: step t is frame start_frame + t * frame_step
  int num_steps = 0;
  std::vector<int> ped_ids;
  std::vector<float> pos_m;     // agents * num_steps * 2
  std::vector<float> offset_m;  // agents * num_steps * 2; offsets as in Track

  int NumAgents() const { return static_cast<int>(ped_ids.size()); }
  float Pos(int agent, int step, int xy) const { return pos_m[(agent * num_steps + step) * 2 + xy]; }
  float Offset(int agent, int step, int xy) const { return offset_m[(agent * num_steps + step) * 2 + xy]; }
  int FrameOfStep(int step) const { return start_frame + step * frame_step; }
};

// The data README's reference counts: A (agent-windows), B (agent-windows of
// windows with >= 2 agents) and the number of such windows.
struct WindowCounts {
  long full = 0;   // A
  long min2 = 0;   // B
  long count = 0;  // windows passing rule B
  WindowCounts& operator+=(const WindowCounts& o) {
    full += o.full;
    min2 += o.min2;
    count += o.count;
    return *this;
  }
};

// Number of fully present agents for each window start step of the scene.
std::vector<int> AgentsPerWindow(const Scene& scene, int steps);

WindowCounts CountWindows(const Scene& scene, const WindowOptions& options = {});

// All windows of the scene with at least options.min_agents agents.
std::vector<Window> BuildWindows(const Scene& scene, const WindowOptions& options = {});

// All windows of every trajectory file under `path` (a file or a folder), files
// in sorted order; a window never spans two files.
std::vector<Window> BuildFolderWindows(const std::string& path, const WindowOptions& options = {});

// The window of `scene` whose observation ends at `frame` (its step
// obs_steps - 1 is that frame), keeping every fully present agent; throws
// UserError if the frame is not on the grid or no agent is present throughout.
Window WindowEndingObservationAt(const Scene& scene, int frame, const WindowOptions& options = {});

}  // namespace modescope
