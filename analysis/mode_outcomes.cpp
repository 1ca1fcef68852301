#include "analysis/mode_outcomes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

namespace modescope {

namespace {

constexpr int kOutcomeParts = 6;  // per mode: final, path, away, along, side, closest

const Track* TrackOf(const Scene& scene, int ped) {
  auto it = std::lower_bound(scene.tracks.begin(), scene.tracks.end(), ped,
                             [](const Track& t, int id) { return t.ped_id < id; });
  return it != scene.tracks.end() && it->ped_id == ped ? &*it : nullptr;
}

// The index of `step` in the track, or -1.
int IndexOf(const Track& t, int step) {
  auto it = std::lower_bound(t.steps.begin(), t.steps.end(), step);
  return it != t.steps.end() && *it == step ? static_cast<int>(it - t.steps.begin()) : -1;
}

}  // namespace

bool OutcomeOf(const Scene& scene, int step, int agent, int neighbor, int steps, double standing_step_m,
               OutcomeParts* out) {
  const Track* a = TrackOf(scene, agent);
  const Track* n = TrackOf(scene, neighbor);
  if (!a || !n) return false;
  const int i = IndexOf(*a, step);
  if (i < 1 || a->steps[i - 1] != step - 1 || i + steps >= static_cast<int>(a->steps.size()) ||
      a->steps[i + steps] != step + steps)
    return false;
  const int j = IndexOf(*n, step);
  if (j < 0) return false;
  const Eigen::Vector2d p = a->pos_m[i], v = a->offset_m[i];
  std::vector<float> truth, cv;
  double closest = std::nan("");
  for (int k = 1; k <= steps; ++k) {
    const Eigen::Vector2d at = a->pos_m[i + k], line = p + k * v;
    truth.push_back(static_cast<float>(at.x()));
    truth.push_back(static_cast<float>(at.y()));
    cv.push_back(static_cast<float>(line.x()));
    cv.push_back(static_cast<float>(line.y()));
    const int jk = IndexOf(*n, step + k);
    if (jk >= 0) {
      const double d = (at - n->pos_m[jk]).norm();
      if (std::isnan(closest) || d < closest) closest = d;
    }
  }
  out->deviation = EffectOf(truth, cv, p, v, n->pos_m[j], standing_step_m);
  out->closest_m = closest;
  return true;
}

ModeOutcomesBuilder::ModeOutcomesBuilder(int modes, const BootstrapOptions& bootstrap, double standing_mps, int steps)
    : modes_(modes), steps_(steps), bootstrap_(bootstrap), standing_mps_(standing_mps), means_(modes * kOutcomeParts) {}

void ModeOutcomesBuilder::Add(const Scene& scene, const ModeRow& r) {
  OutcomeParts o;
  if (!OutcomeOf(scene, r.step, r.agent, r.neighbor, steps_, standing_mps_ * scene.options.step_s, &o)) {
    ++without_;
    return;
  }
  const int unit = units_.Of(r.scene, r.agent, r.neighbor);
  ++edges_;
  const double values[kOutcomeParts] = {o.deviation.final_m, o.deviation.path_m, o.deviation.away_m,
                                     o.deviation.along_m, o.deviation.side_m, o.closest_m};
  for (int k = 0; k < kOutcomeParts; ++k) means_.Add(unit, r.mode * kOutcomeParts + k, values[k]);
}

ModeOutcomes ModeOutcomesBuilder::Finish() const {
  ModeOutcomes out;
  out.modes = modes_;
  out.steps = steps_;
  out.edges = edges_;
  out.without_future = without_;
  out.tracks = units_.Count();
  out.bootstrap = bootstrap_;
  const auto mean = means_.Means();
  const auto n = means_.Counts();
  const auto ci = means_.Intervals(bootstrap_);
  for (int g = 0; g < modes_; ++g) {
    auto stat = [&](int k) {
      EffectStat s;
      const int i = g * kOutcomeParts + k;
      s.mean = mean[i];
      s.n = n[i];
      s.ci = ci[i];
      return s;
    };
    OutcomeSummary o;
    o.deviation.final_m = stat(0);
    o.deviation.path_m = stat(1);
    o.deviation.away_m = stat(2);
    o.deviation.along_m = stat(3);
    o.deviation.side_m = stat(4);
    o.closest_m = stat(5);
    out.by_mode.push_back(o);
  }
  return out;
}

std::string ToJson(const ModeOutcomes& o) {
  nlohmann::json j = {{"modes", o.modes},
                      {"future_steps", o.steps},
                      {"edges", o.edges},
                      {"without_future", o.without_future},
                      {"tracks", o.tracks},
                      {"bootstrap", {{"unit", "agent-neighbour track of one scene"},
                                     {"resamples", o.bootstrap.resamples},
                                     {"level", o.bootstrap.level},
                                     {"seed", o.bootstrap.seed}}},
                      {"about", "the agent's true future against constant velocity from the edge's step, in the "
                                "agent's frame there (metres)"}};
  for (int g = 0; g < o.modes; ++g) {
    const OutcomeSummary& s = o.by_mode[g];
    j["by_mode"].push_back({{"mode", g + 1},
                            {"final_m", ToJsonValue(s.deviation.final_m)},
                            {"path_m", ToJsonValue(s.deviation.path_m)},
                            {"away_m", ToJsonValue(s.deviation.away_m)},
                            {"along_m", ToJsonValue(s.deviation.along_m)},
                            {"side_m", ToJsonValue(s.deviation.side_m)},
                            {"closest_m", ToJsonValue(s.closest_m)}});
  }
  return j.dump(1) + "\n";
}

std::string ToMarkdown(const ModeOutcomes& o) {
  std::ostringstream md;
  md << "## What follows each mode in the data\n\n"
     << "The agent's true position " << o.steps << " steps after the edge's step against constant velocity from it, "
     << "in the agent's frame there; no model involved. " << o.edges << " edges (" << o.tracks
     << " agent-neighbour tracks; " << o.without_future
     << " left out, the agent's future not in the data). Centimetres, 95 % intervals from resampled tracks.\n\n"
     << "| mode | final deviation | path | away from neighbour | along heading | sideways, away | closest approach |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (int g = 0; g < o.modes; ++g) {
    const OutcomeSummary& s = o.by_mode[g];
    auto cell = [](const EffectStat& e) { return FormatEffectStat(e, 100, "%.1f"); };
    md << "| " << g + 1 << " | " << cell(s.deviation.final_m) << " | " << cell(s.deviation.path_m) << " | "
       << cell(s.deviation.away_m) << " | " << cell(s.deviation.along_m) << " | " << cell(s.deviation.side_m) << " | "
       << cell(s.closest_m) << " |\n";
  }
  return md.str();
}

}  // namespace modescope
