#include "analysis/mode_effects.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/interaction_types.h"
#include "base/user_error.h"
#include "model/edge_effects.h"
#include "model/data/window.h"

namespace modescope {

namespace {

constexpr int kParts = 6;  // final, path, away, along, side, nothing
constexpr int kScenarios = 5;
// The groups of edges each mode is summarised over: every edge, each scenario, each interaction
// type (edges held in the mode), and the edges the model puts in it (as it has them).
// The own-effect groups take every edge as the model has it whatever its mode (kept as mode 0).
constexpr int kHeld = 0, kScenario0 = 1, kInteraction0 = kScenario0 + kScenarios,
              kAsModelled = kInteraction0 + kInteractionTypes, kOwnAll = kAsModelled + 1, kOwnScenario0 = kOwnAll + 1,
              kOwnInteraction0 = kOwnScenario0 + kScenarios, kGroups = kOwnInteraction0 + kInteractionTypes;

int Stat(int group, int mode, int part, int modes) { return (group * modes + mode) * kParts + part; }

void AddParts(ClusterMeans& m, int unit, int group, int mode, int modes, const EffectParts& p, double nothing_m) {
  const double values[kParts] = {p.final_m, p.path_m, p.away_m, p.along_m, p.side_m, p.final_m < nothing_m ? 1.0 : 0.0};
  for (int k = 0; k < kParts; ++k) m.Add(unit, Stat(group, mode, k, modes), values[k]);
}

EffectSummary SummaryOf(const std::vector<double>& mean, const std::vector<long>& n, const std::vector<Interval>& ci,
                        int group, int mode, int modes) {
  auto stat = [&](int part) {
    const int s = Stat(group, mode, part, modes);
    EffectStat e;
    e.mean = mean[s];
    e.n = n[s];
    e.ci = ci[s];
    return e;
  };
  return {stat(0), stat(1), stat(2), stat(3), stat(4), stat(5)};
}

}  // namespace

const char* const kEffectLabelRule =
    "a mode is \"no interaction\" when the upper end of its mean final effect's interval is under the "
    "does-nothing threshold; \"avoiding\" when its mean away-from-neighbour effect is positive and its "
    "interval lies above every other mode's; \"slowing\" (\"speeding\") when its mean along-heading effect "
    "is negative (positive) and its interval lies below (above) every other mode's; otherwise unlabelled. "
    "Effects are each edge in the mode the model gives it, as the model has it, against the neighbour left out "
    "(the held-in-every-mode labels read the same rule off every edge held in the mode), 95 % intervals from "
    "resampled agent-neighbour tracks";

void EffectsOptions::Check() const {
  relation.Check();
  bootstrap.Check();
  CheckUser(nothing_m > 0, "--nothing: expected a positive distance in metres");
}

double FinalEffectOf(const std::vector<float>& forecast, const std::vector<float>& left_out) {
  const size_t last = forecast.size() - 2;
  return Eigen::Vector2d(double(forecast[last]) - left_out[last], double(forecast[last + 1]) - left_out[last + 1]).norm();
}

EffectParts EffectOf(const std::vector<float>& forecast, const std::vector<float>& left_out,
                     const Eigen::Vector2d& agent_pos, const Eigen::Vector2d& agent_offset,
                     const Eigen::Vector2d& neighbor_pos, double standing_step_m) {
  EffectParts p;
  const size_t steps = forecast.size() / 2;
  Eigen::Vector2d d = Eigen::Vector2d::Zero();
  for (size_t t = 0; t < steps; ++t) {
    d = Eigen::Vector2d(double(forecast[2 * t]) - left_out[2 * t], double(forecast[2 * t + 1]) - left_out[2 * t + 1]);
    p.path_m += d.norm();
  }
  p.path_m /= std::max<size_t>(steps, 1);
  p.final_m = d.norm();
  const Eigen::Vector2d apart = agent_pos - neighbor_pos;
  p.away_m = apart.norm() > 0 ? d.dot(apart.normalized()) : std::nan("");
  if (agent_offset.norm() < standing_step_m) {
    p.along_m = p.side_m = std::nan("");
  } else {
    const Eigen::Vector2d heading = agent_offset.normalized(), left(-heading.y(), heading.x());
    p.along_m = d.dot(heading);
    // The side away from the neighbour: right of the heading when the neighbour is on the left.
    const double neighbor_left = left.dot(neighbor_pos - agent_pos);
    p.side_m = d.dot(neighbor_left > 0 ? Eigen::Vector2d(-left) : left);
  }
  return p;
}

void ForEachEffectRow(const Predictor& model, const std::vector<Scene>& scenes, const EffectsOptions& o,
                      const std::function<void(const EffectRow&)>& row,
                      const std::function<void(size_t, size_t, const std::string&, long)>& on_scene) {
  for (size_t si = 0; si < scenes.size(); ++si) {
    const long edges = ForEachEffectRowOfScene(model, scenes[si], o, row);
    if (on_scene) on_scene(si, scenes.size(), scenes[si].name, edges);
  }
}

long ForEachEffectRowOfScene(const Predictor& model, const Scene& scene, const EffectsOptions& o,
                             const std::function<void(const EffectRow&)>& row) {
  o.Check();
  const ModelOptions& mo = model.Options();
  const int g = mo.modes, obs = mo.window.obs_steps;
  {
    const std::vector<Window> windows = BuildWindows(scene, mo.window);
    std::vector<const Window*> ptrs;
    for (const Window& w : windows) ptrs.push_back(&w);
    const auto effects = EdgeEffects(model, ptrs);
    InteractionClassifier interaction(scene);
    const double standing_step_m = o.relation.standing_mps * scene.options.step_s;
    long edges = 0;
    for (size_t wi = 0; wi < windows.size(); ++wi) {
      const Window& w = windows[wi];
      const int step = w.start_step + obs - 1;
      for (const EdgeEffect& e : effects[wi]) {
        auto at = [&](int a, bool offset) {
          return Eigen::Vector2d(offset ? w.Offset(a, obs - 1, 0) : w.Pos(a, obs - 1, 0),
                                 offset ? w.Offset(a, obs - 1, 1) : w.Pos(a, obs - 1, 1));
        };
        EffectRow r;
        r.scene = scene.name;
        r.step = step;
        r.frame = scene.FrameOfStep(step);
        r.agent = w.ped_ids[e.agent];
        r.neighbor = w.ped_ids[e.neighbor];
        r.mode = e.mode;
        r.rel = Relate(at(e.agent, false), at(e.agent, true), at(e.neighbor, false), at(e.neighbor, true),
                       scene.options.step_s, o.relation);
        r.interaction = interaction.TypeAt(step, r.agent, r.neighbor);
        const std::vector<float>& left_out = e.forecast_m[LeftOutIndex(g)];
        for (int c = 0; c <= g; ++c) {
          const int which = c < g ? c : AsModelledIndex(g);
          r.effect.push_back(
              EffectOf(e.forecast_m[which], left_out, at(e.agent, false), at(e.agent, true), at(e.neighbor, false),
                       standing_step_m));
        }
        row(r);
        ++edges;
      }
    }
    return edges;
  }
}

uint64_t OwnEffects::Key(int step, int agent, int neighbor) {
  return (static_cast<uint64_t>(static_cast<uint32_t>(step)) << 42) ^
         (static_cast<uint64_t>(static_cast<uint32_t>(agent)) << 21) ^ static_cast<uint32_t>(neighbor);
}

void OwnEffects::Add(int step, int agent, int neighbor, double final_m) {
  CheckUser(step >= 0 && step < (1 << 21) && agent >= 0 && agent < (1 << 21) && neighbor >= 0 && neighbor < (1 << 21),
            "effects: step or pedestrian id out of range (0 to 2097151)");
  effect_[Key(step, agent, neighbor)] = final_m;
}

double OwnEffects::At(int step, int agent, int neighbor) const {
  if (step < 0 || agent < 0 || neighbor < 0) return std::nan("");
  const auto it = effect_.find(Key(step, agent, neighbor));
  return it == effect_.end() ? std::nan("") : it->second;
}

bool HasEdgeEffects(const Predictor& model) {
  return model.Options().DiscreteModes();
}

std::vector<double> EdgeEffectsAtFrame(const Predictor& model, const Scene& scene, int frame, const FrameModes& modes) {
  std::vector<double> out(modes.edges.size(), std::nan(""));
  if (!HasEdgeEffects(model) || modes.edges.empty()) return out;
  Window w;
  try {
    w = WindowEndingObservationAt(scene, frame, model.Options().window);
  } catch (const UserError&) {
    return out;  // no window of the model's length ends here
  }
  const int g = model.Options().modes;
  std::map<std::pair<int, int>, double> own;  // (agent id, neighbour id)
  const auto effects = EdgeEffects(model, {&w});
  for (const EdgeEffect& e : effects[0])
    own[{w.ped_ids[e.agent], w.ped_ids[e.neighbor]}] =
        FinalEffectOf(e.forecast_m[AsModelledIndex(g)], e.forecast_m[LeftOutIndex(g)]);
  for (size_t i = 0; i < modes.edges.size(); ++i) {
    const auto it = own.find({modes.ped_ids[modes.edges[i].agent], modes.ped_ids[modes.edges[i].neighbor]});
    if (it != own.end()) out[i] = it->second;
  }
  return out;
}

void OwnEffects::Add(const EffectRow& row) { Add(row.step, row.agent, row.neighbor, row.effect.back().final_m); }

OwnEffects OwnEffectsOfScene(const Predictor& model, const Scene& scene) {
  OwnEffects own;
  if (!HasEdgeEffects(model)) return own;
  ForEachEffectRowOfScene(model, scene, EffectsOptions{}, [&](const EffectRow& r) { own.Add(r); });
  return own;
}

ModeEffects MeasureModeEffects(const Predictor& model, const std::vector<Scene>& scenes, const EffectsOptions& o,
                               const std::function<void(size_t, size_t, const std::string&, long)>& on_scene,
                               std::vector<OwnEffects>* own) {
  ModeEffectsBuilder builder(model.Options().modes, o);
  if (own) own->assign(1, OwnEffects{});  // the scene's rows come before its on_scene
  ForEachEffectRow(
      model, scenes, o,
      [&](const EffectRow& row) {
        builder.Add(row);
        if (own) own->back().Add(row);
      },
      [&](size_t i, size_t n, const std::string& name, long edges) {
        if (own && i + 1 < n) own->emplace_back();
        if (on_scene) on_scene(i, n, name, edges);
      });
  if (own) own->resize(scenes.size());
  return builder.Finish();
}

ModeEffectsBuilder::ModeEffectsBuilder(int modes, const EffectsOptions& o)
    : modes_(modes), o_(o), own_(modes, 0), means_(kGroups * modes * kParts) {}

void ModeEffectsBuilder::Add(const EffectRow& r) {
  const int unit = units_.Of(r.scene, r.agent, r.neighbor);
  ++edges_;
  ++own_[r.mode];
  for (int g = 0; g < modes_; ++g) {
    AddParts(means_, unit, kHeld, g, modes_, r.effect[g], o_.nothing_m);
    AddParts(means_, unit, kScenario0 + static_cast<int>(r.rel.scenario), g, modes_, r.effect[g], o_.nothing_m);
    if (r.interaction >= 0) AddParts(means_, unit, kInteraction0 + r.interaction, g, modes_, r.effect[g], o_.nothing_m);
  }
  AddParts(means_, unit, kAsModelled, r.mode, modes_, r.effect[modes_], o_.nothing_m);
  AddParts(means_, unit, kOwnAll, 0, modes_, r.effect[modes_], o_.nothing_m);
  AddParts(means_, unit, kOwnScenario0 + static_cast<int>(r.rel.scenario), 0, modes_, r.effect[modes_], o_.nothing_m);
  if (r.interaction >= 0) AddParts(means_, unit, kOwnInteraction0 + r.interaction, 0, modes_, r.effect[modes_], o_.nothing_m);
}

ModeEffects ModeEffectsBuilder::Finish() const {
  ModeEffects e;
  e.modes = modes_;
  e.edges = edges_;
  e.tracks = units_.Count();
  e.own = own_;
  e.options = o_;
  const std::vector<double> mean = means_.Means();
  const std::vector<long> n = means_.Counts();
  const std::vector<Interval> ci = means_.Intervals(o_.bootstrap);
  for (int g = 0; g < modes_; ++g) {
    e.held.push_back(SummaryOf(mean, n, ci, kHeld, g, modes_));
    e.as_modelled.push_back(SummaryOf(mean, n, ci, kAsModelled, g, modes_));
  }
  e.held_by_scenario.resize(kScenarios);
  for (int s = 0; s < kScenarios; ++s)
    for (int g = 0; g < modes_; ++g) e.held_by_scenario[s].push_back(SummaryOf(mean, n, ci, kScenario0 + s, g, modes_));
  e.held_by_interaction.resize(kInteractionTypes);
  for (int t = 0; t < kInteractionTypes; ++t)
    for (int g = 0; g < modes_; ++g)
      e.held_by_interaction[t].push_back(SummaryOf(mean, n, ci, kInteraction0 + t, g, modes_));
  e.own_all = SummaryOf(mean, n, ci, kOwnAll, 0, modes_);
  for (int c = 0; c < kScenarios; ++c) e.own_by_scenario.push_back(SummaryOf(mean, n, ci, kOwnScenario0 + c, 0, modes_));
  for (int t = 0; t < kInteractionTypes; ++t)
    e.own_by_interaction.push_back(SummaryOf(mean, n, ci, kOwnInteraction0 + t, 0, modes_));
  e.labels = LabelModesByEffect(e.as_modelled, o_.nothing_m);
  e.held_labels = LabelModesByEffect(e.held, o_.nothing_m);
  return e;
}

std::vector<std::string> LabelModesByEffect(const std::vector<EffectSummary>& held, double nothing_m) {
  // `held` is whichever effects are read: as modelled (the labels) or held in every mode.
  const int modes = static_cast<int>(held.size());
  // Mode g's interval of `part` lies above (sign +1) or below (-1) every other mode's.
  auto apart = [&](int g, EffectStat EffectSummary::*part, int sign) {
    const EffectStat& s = held[g].*part;
    if (!s.ci.valid || modes < 2) return false;
    for (int h = 0; h < modes; ++h) {
      if (h == g) continue;
      const EffectStat& o = held[h].*part;
      if (!o.ci.valid) return false;
      if (sign > 0 ? !(s.ci.lo > o.ci.hi) : !(s.ci.hi < o.ci.lo)) return false;
    }
    return true;
  };
  std::vector<std::string> labels;
  for (int g = 0; g < modes; ++g) {
    std::vector<std::string> names;
    if (held[g].final_m.ci.valid && held[g].final_m.ci.hi < nothing_m) names.push_back("no interaction");
    if (held[g].away_m.mean > 0 && apart(g, &EffectSummary::away_m, +1)) names.push_back("avoiding");
    if (held[g].along_m.mean < 0 && apart(g, &EffectSummary::along_m, -1)) names.push_back("slowing");
    if (held[g].along_m.mean > 0 && apart(g, &EffectSummary::along_m, +1)) names.push_back("speeding");
    std::string label;
    for (const std::string& n : names) label += (label.empty() ? "" : ", ") + n;
    labels.push_back(label.empty() ? "unlabelled" : label);
  }
  return labels;
}

namespace {

nlohmann::json SummaryJson(const EffectSummary& s) {
  return {{"final_m", ToJsonValue(s.final_m)}, {"path_m", ToJsonValue(s.path_m)}, {"away_m", ToJsonValue(s.away_m)},
          {"along_m", ToJsonValue(s.along_m)}, {"side_m", ToJsonValue(s.side_m)}, {"does_nothing_share", ToJsonValue(s.nothing)}};
}

void SummaryTable(std::ostringstream& o, const std::vector<EffectSummary>& rows, const std::vector<std::string>& names,
                  const char* what = "mode") {
  o << "| " << what << " | final (cm) | path (cm) | away (cm) | along heading (cm) | sideways, away (cm) | does nothing |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (size_t g = 0; g < rows.size(); ++g) {
    const EffectSummary& s = rows[g];
    o << "| " << names[g] << " | " << FormatEffectStat(s.final_m, 100, "%.1f") << " | " << FormatEffectStat(s.path_m, 100, "%.1f") << " | "
      << FormatEffectStat(s.away_m, 100, "%.1f") << " | " << FormatEffectStat(s.along_m, 100, "%.1f") << " | " << FormatEffectStat(s.side_m, 100, "%.1f")
      << " | " << FormatEffectStat(s.nothing, 100, "%.0f %%") << " |\n";
  }
}

// Each mode's mean away-from-neighbour effect held in it, per category (a row per mode).
void AwayByCategory(std::ostringstream& o, const std::string& what, const std::vector<const char*>& names,
                    const std::vector<std::vector<EffectSummary>>& by, int modes) {
  o << "\n## Held in each mode, per " << what << " (mean final effect away from the neighbour, cm)\n\n| mode |";
  for (const char* n : names) o << " " << n << " |";
  o << "\n|---|";
  for (size_t c = 0; c < names.size(); ++c) o << "---|";
  o << "\n";
  for (int g = 0; g < modes; ++g) {
    o << "| " << g + 1 << " |";
    for (size_t c = 0; c < by.size(); ++c) o << " " << FormatEffectStat(by[c][g].away_m, 100, "%.1f") << " |";
    o << "\n";
  }
}

}  // namespace

nlohmann::json ToJsonValue(const EffectStat& s) {
  nlohmann::json j = {{"n", s.n}};
  j["mean"] = s.n > 0 ? nlohmann::json(s.mean) : nlohmann::json(nullptr);
  if (s.ci.valid) j["ci95"] = {s.ci.lo, s.ci.hi};
  return j;
}

std::string FormatEffectStat(const EffectStat& s, double scale, const char* format) {
  if (s.n == 0) return "–";
  char buf[96];
  if (s.ci.valid) {
    char f[64];
    std::snprintf(f, sizeof f, "%s [%s, %s]", format, format, format);
    std::snprintf(buf, sizeof buf, f, s.mean * scale, s.ci.lo * scale, s.ci.hi * scale);
  } else {
    std::snprintf(buf, sizeof buf, format, s.mean * scale);
  }
  return buf;
}

std::string ToJson(const ModeEffects& e) {
  nlohmann::json j;
  j["modes"] = e.modes;
  j["edges"] = e.edges;
  j["tracks"] = e.tracks;
  j["does_nothing_m"] = e.options.nothing_m;
  j["bootstrap"] = {{"unit", "agent-neighbour track of one scene"}, {"resamples", e.options.bootstrap.resamples},
                    {"level", e.options.bootstrap.level}, {"seed", e.options.bootstrap.seed}};
  j["label_rule"] = kEffectLabelRule;
  for (int g = 0; g < e.modes; ++g) {
    nlohmann::json m = {{"mode", g + 1}, {"label", e.labels[g]}, {"held_label", e.held_labels[g]}, {"own_edges", e.own[g]}};
    m["held"] = SummaryJson(e.held[g]);
    m["as_modelled"] = SummaryJson(e.as_modelled[g]);
    for (size_t s = 0; s < e.held_by_scenario.size(); ++s)
      m["held_by_scenario"][kScenarioNames[s]] = SummaryJson(e.held_by_scenario[s][g]);
    for (size_t t = 0; t < e.held_by_interaction.size(); ++t)
      m["held_by_interaction"][kInteractionTypeNames[t]] = SummaryJson(e.held_by_interaction[t][g]);
    j["by_mode"].push_back(m);
  }
  // How many edges matter at all: every edge as the model has it, whatever its mode.
  nlohmann::json own = {{"all", SummaryJson(e.own_all)}};
  for (size_t c = 0; c < e.own_by_scenario.size(); ++c) own["by_scenario"][kScenarioNames[c]] = SummaryJson(e.own_by_scenario[c]);
  for (size_t t = 0; t < e.own_by_interaction.size(); ++t)
    own["by_interaction"][kInteractionTypeNames[t]] = SummaryJson(e.own_by_interaction[t]);
  j["own"] = own;
  return j.dump(1) + "\n";
}

std::string ToMarkdown(const ModeEffects& e) {
  std::ostringstream o;
  std::vector<std::string> names;
  for (int g = 0; g < e.modes; ++g) names.push_back(std::to_string(g + 1) + " (" + e.labels[g] + ")");
  o << "# What each mode does to the forecast\n\n"
    << e.edges << " edges (" << e.tracks << " agent-neighbour tracks). An effect is the agent's single forecast "
    << "with the edge in the mode, minus its forecast with the neighbour left out, in the agent's frame at its last "
    << "observed step; means with 95 % intervals from " << e.options.bootstrap.resamples
    << " resamples of whole tracks. \"Does nothing\": a final effect under " << e.options.nothing_m * 100 << " cm.\n\n"
    << "## How many edges matter (each as the model has it, whatever its mode)\n\n";
  std::vector<EffectSummary> own_rows = {e.own_all};
  std::vector<std::string> own_groups = {"every edge"};
  for (size_t c = 0; c < e.own_by_scenario.size(); ++c) {
    own_rows.push_back(e.own_by_scenario[c]);
    own_groups.push_back(std::string("scenario ") + kScenarioNames[c]);
  }
  for (size_t t = 0; t < e.own_by_interaction.size(); ++t) {
    own_rows.push_back(e.own_by_interaction[t]);
    own_groups.push_back(std::string("TrajNet++ ") + kInteractionTypeNames[t]);
  }
  SummaryTable(o, own_rows, own_groups, "edges of");
  o << "\n## The edges the model puts in each mode, as it has them\n\n";
  std::vector<std::string> own_names;
  for (int g = 0; g < e.modes; ++g)
    own_names.push_back(std::to_string(g + 1) + " (" + e.labels[g] + "; " + std::to_string(e.own[g]) + " edges)");
  SummaryTable(o, e.as_modelled, own_names);
  o << "\nLabels: " << kEffectLabelRule << ".\n\n## Every edge held in each mode (a second view)\n\n"
    << "Holding an edge in a mode the model would not give it puts the network outside what it was trained on: "
    << "these effects are larger than any the data show (docs/MODES.md), and their labels are a second view only.\n\n";
  std::vector<std::string> held_names;
  for (int g = 0; g < e.modes; ++g) held_names.push_back(std::to_string(g + 1) + " (held: " + e.held_labels[g] + ")");
  SummaryTable(o, e.held, held_names);
  AwayByCategory(o, "scenario", std::vector<const char*>(kScenarioNames.begin(), kScenarioNames.end()),
                 e.held_by_scenario, e.modes);
  AwayByCategory(o, "TrajNet++ interaction type",
                 std::vector<const char*>(kInteractionTypeNames.begin(), kInteractionTypeNames.end()),
                 e.held_by_interaction, e.modes);
  return o.str();
}

}  // namespace modescope
