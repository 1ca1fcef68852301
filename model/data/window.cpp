#include "model/data/window.h"

#include "base/user_error.h"

namespace modescope {
namespace {

// Calls fn(track_index, first_entry, run_length) for every gap-free run of every track.
template <typename Fn>
void ForEachRun(const Scene& scene, Fn fn) {
  for (int ti = 0; ti < static_cast<int>(scene.tracks.size()); ++ti) {
    const Track& t = scene.tracks[ti];
    int k0 = 0;
    for (int k = 1; k <= static_cast<int>(t.steps.size()); ++k) {
      if (k == static_cast<int>(t.steps.size()) || t.steps[k] != t.steps[k - 1] + 1) {
        fn(ti, k0, k - k0);
        k0 = k;
      }
    }
  }
}

Window MakeWindow(const Scene& scene, int start_step, int steps, const std::vector<std::pair<int, int>>& members) {
  Window w;
  w.scene = scene.name;
  w.start_step = start_step;
  w.start_frame = scene.FrameOfStep(start_step);
  w.frame_step = scene.options.frame_step;
  w.num_steps = steps;
  const size_t n = members.size();
  w.ped_ids.reserve(n);
  w.pos_m.resize(n * steps * 2);
  w.offset_m.resize(n * steps * 2);
  for (size_t a = 0; a < n; ++a) {
    const Track& t = scene.tracks[members[a].first];
    w.ped_ids.push_back(t.ped_id);
    for (int s = 0; s < steps; ++s) {
      const int k = members[a].second + s;
      for (int xy = 0; xy < 2; ++xy) {
        w.pos_m[(a * steps + s) * 2 + xy] = static_cast<float>(t.pos_m[k][xy]);
        w.offset_m[(a * steps + s) * 2 + xy] = static_cast<float>(t.offset_m[k][xy]);
      }
    }
  }
  return w;
}

}  // namespace

void WindowOptions::Check() const {
  CheckUser(obs_steps >= 2, "--obs: expected at least 2 observed steps, got " + std::to_string(obs_steps));
  CheckUser(pred_steps >= 1, "--pred: expected at least 1 predicted step, got " + std::to_string(pred_steps));
  CheckUser(min_agents >= 1, "--min-agents: expected at least 1, got " + std::to_string(min_agents));
}

std::vector<int> AgentsPerWindow(const Scene& scene, int steps) {
  std::vector<int> agents(std::max(0, scene.num_steps - steps + 1), 0);
  ForEachRun(scene, [&](int ti, int k0, int len) {
    const int s0 = scene.tracks[ti].steps[k0];
    for (int s = s0; s + steps <= s0 + len; ++s) ++agents[s];
  });
  return agents;
}

WindowCounts CountWindows(const Scene& scene, const WindowOptions& options) {
  options.Check();
  WindowCounts c;
  for (int n : AgentsPerWindow(scene, options.Steps())) {
    c.full += n;
    if (n >= options.min_agents) {
      c.min2 += n;
      ++c.count;
    }
  }
  return c;
}

std::vector<Window> BuildWindows(const Scene& scene, const WindowOptions& options) {
  options.Check();
  const int steps = options.Steps();
  // members[start] = (track, first entry) of every agent present throughout; tracks come in ped order.
  std::vector<std::vector<std::pair<int, int>>> members(std::max(0, scene.num_steps - steps + 1));
  ForEachRun(scene, [&](int ti, int k0, int len) {
    const int s0 = scene.tracks[ti].steps[k0];
    for (int s = s0; s + steps <= s0 + len; ++s) members[s].push_back({ti, k0 + (s - s0)});
  });
  std::vector<Window> windows;
  for (int s = 0; s < static_cast<int>(members.size()); ++s) {
    if (static_cast<int>(members[s].size()) >= options.min_agents) windows.push_back(MakeWindow(scene, s, steps, members[s]));
  }
  return windows;
}

std::vector<Window> BuildFolderWindows(const std::string& path, const WindowOptions& options) {
  std::vector<Window> windows;
  for (const std::string& f : ListSceneFiles(path)) {
    for (Window& w : BuildWindows(LoadScene(f), options)) windows.push_back(std::move(w));
  }
  return windows;
}

Window WindowEndingObservationAt(const Scene& scene, int frame, const WindowOptions& options) {
  options.Check();
  const int step_frames = scene.options.frame_step;
  CheckUser((frame - scene.first_frame) % step_frames == 0,
            "--frame: " + std::to_string(frame) + " is off the " + std::to_string(step_frames) + "-frame grid of " +
                scene.name);
  const int steps = options.Steps();
  const int start = (frame - scene.first_frame) / step_frames - (options.obs_steps - 1);
  std::vector<std::pair<int, int>> members;
  if (start >= 0 && start + steps <= scene.num_steps) {
    for (const Presence& p : scene.present[start]) {
      const Track& t = scene.tracks[p.track];
      const int last = p.index + steps - 1;
      if (last < static_cast<int>(t.steps.size()) && t.steps[last] == start + steps - 1) members.push_back({p.track, p.index});
    }
  }
  CheckUser(!members.empty(), "--frame: no pedestrian of " + scene.name + " is present in all " + std::to_string(steps) +
                                  " steps of the window whose observation ends at frame " + std::to_string(frame));
  return MakeWindow(scene, start, steps, members);
}

}  // namespace modescope
