#include "analysis/mode_table.h"

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "analysis/frame_modes.h"
#include "analysis/interaction_types.h"
#include "analysis/mode_consensus.h"
#include "analysis/mode_effects.h"
#include "analysis/reference_partition.h"
#include "base/read_file.h"
#include "base/user_error.h"

namespace modescope {

void ForEachModeRow(const Predictor& model, const Scene& scene, const Neighborhood* rule,
                    const RelationOptions& relation, const std::function<void(const ModeRow&)>& row) {
  ForEachModeRow(scene, [&](int step) { return ModesAtStep(model, scene, step, rule); }, relation, row);
}

void ForEachModeRow(const Scene& scene, const std::function<FrameModes(int step)>& modes_at,
                    const RelationOptions& relation, const std::function<void(const ModeRow&)>& row) {
  ModeRow r;
  r.scene = scene.name;
  InteractionClassifier interaction(scene);
  for (int step = 0; step < scene.num_steps; ++step) {
    if (scene.present[step].size() < 2) continue;
    const FrameModes fm = modes_at(step);
    r.frame = fm.frame;
    r.step = step;
    for (const EdgeMode& e : fm.edges) {
      r.agent = fm.ped_ids[e.agent];
      r.neighbor = fm.ped_ids[e.neighbor];
      r.probs = e.probs;
      r.mode = e.mode;
      r.rel = Relate(fm.pos_m[e.agent], fm.offset_m[e.agent], fm.pos_m[e.neighbor], fm.offset_m[e.neighbor],
                     scene.options.step_s, relation);
      r.interaction = interaction.TypeAt(step, r.agent, r.neighbor);
      row(r);
    }
  }
}

namespace {

// The scenes of a table, one at a time: read from a file or folder, or already in memory.
using EachScene = std::function<void(const std::function<void(size_t, size_t, const Scene&)>&)>;

EachScene ScenesUnder(const std::string& data, const SceneOptions& options) {
  return [&data, &options](const std::function<void(size_t, size_t, const Scene&)>& each) {
    const auto files = ListSceneFiles(data);
    for (size_t i = 0; i < files.size(); ++i) each(i, files.size(), LoadScene(files[i], options));
  };
}

EachScene ScenesIn(const std::vector<Scene>& scenes) {
  return [&scenes](const std::function<void(size_t, size_t, const Scene&)>& each) {
    for (size_t i = 0; i < scenes.size(); ++i) each(i, scenes.size(), scenes[i]);
  };
}

void StreamRows(const EachScene& scenes, const ModeSource& source, const RelationOptions& relation,
                const SceneOptions& scene_options, const std::function<void(int modes)>& on_modes,
                const std::function<void(const ModeRow&)>& row,
                const std::function<void(size_t, size_t, const std::string&, long)>& on_scene) {
  std::unique_ptr<Predictor> model;
  ReferencePartition partition;
  Neighborhood rule;  // the model's own, radius:4 for the reference
  if (source.reference_fit.empty()) {
    model = std::make_unique<Predictor>(Predictor::Load(source.model_path));
    rule = model->Options().neighborhood;
  }
  if (!source.neighborhood.empty()) rule = Neighborhood::Parse(source.neighborhood);
  if (!model) {
    partition = FitReferencePartition(
        EdgeDescriptors(LoadScenes(source.reference_fit, scene_options), rule, source.reference_frame),
        source.reference_modes, source.reference_seed, source.reference_frame);
  }
  on_modes(model ? model->Options().modes : source.reference_modes);
  scenes([&](size_t i, size_t n, const Scene& scene) {
    long edges = 0;
    auto modes_at = [&](int step) {
      return model ? ModesAtStep(*model, scene, step, &rule) : ReferenceModesAtStep(partition, scene, step, rule);
    };
    const OwnEffects own = model && source.effects ? OwnEffectsOfScene(*model, scene) : OwnEffects{};
    ForEachModeRow(scene, modes_at, relation, [&](const ModeRow& r) {
      ++edges;
      if (own.Size() == 0) return row(r);
      ModeRow with = r;
      with.effect_m = own.At(r.step, r.agent, r.neighbor);
      row(with);
    });
    if (on_scene) on_scene(i, n, scene.name, edges);
  });
}

void StreamConsensus(const EachScene& scenes, const std::vector<ModeSource>& sources, const RelationOptions& relation,
                     const SceneOptions& scene_options, const std::function<void(int modes)>& on_modes,
                     const std::function<void(const ModeConsensus&)>& on_runs,
                     const std::function<void(const ModeRow&)>& row,
                     const std::function<void(size_t, size_t, const std::string&, long)>& on_scene) {
  CheckUser(!sources.empty(), "modes: no model");
  // Each run once for its modes (only the labels and the edges' keys are kept: a table can outgrow
  // memory), then the first run again for its rows with the consensus beside them.
  struct Key {
    int scene, step, agent, neighbor;
    bool operator==(const Key& o) const {
      return scene == o.scene && step == o.step && agent == o.agent && neighbor == o.neighbor;
    }
  };
  std::vector<Key> keys;
  std::vector<std::vector<int>> runs(sources.size());
  // With effects: every run's effect_m of each edge (whether it matters there), and the first run's
  // values for the rows written.
  const bool effects = sources[0].effects;
  std::vector<std::vector<bool>> matters(sources.size());
  std::vector<double> first_effect;
  int modes = 0;
  for (size_t m = 0; m < sources.size(); ++m) {
    int scene = -1;
    size_t e = 0;
    std::string last_scene;
    ModeSource modes_only = sources[m];
    modes_only.effects = effects;
    StreamRows(
        scenes, modes_only, relation, scene_options,
        [&](int g) {
          CheckUser(m == 0 || g == modes, sources[m].model_path + ": " + std::to_string(g) + " modes, the first model " +
                                              std::to_string(modes) + " (consensus needs runs of one recipe)");
          modes = g;
        },
        [&](const ModeRow& r) {
          if (r.scene != last_scene) ++scene, last_scene = r.scene;
          const Key k{scene, r.step, r.agent, r.neighbor};
          if (m == 0) keys.push_back(k);
          else
            CheckUser(e < keys.size() && keys[e] == k,
                      sources[m].model_path + ": its edges differ from the first model's (another neighbourhood rule? "
                                              "--neighborhood gives every model one)");
          runs[m].push_back(r.mode);
          if (effects) {
            matters[m].push_back(r.effect_m >= sources[0].min_effect_m);
            if (m == 0) first_effect.push_back(r.effect_m);
          }
          ++e;
        },
        on_scene);
    CheckUser(runs[m].size() == keys.size(), sources[m].model_path + ": its edges differ from the first model's");
  }
  ModeConsensus c = ConsensusOf(runs, modes);
  if (effects) {
    // The agreement over the edges that matter in every run.
    double sum = 0;
    c.matter_edges = 0;
    for (size_t e = 0; e < keys.size(); ++e) {
      bool all = true;
      for (const auto& run : matters) all = all && run[e];
      if (!all) continue;
      ++c.matter_edges;
      sum += c.agreement[e];
    }
    c.matter_mean_agreement = c.matter_edges > 0 ? sum / c.matter_edges : 0;
  }
  on_modes(modes);
  if (on_runs) on_runs(c);
  size_t e = 0;
  ModeSource first = sources[0];
  first.effects = false;  // the first pass's effects, kept
  StreamRows(scenes, first, relation, scene_options, [](int) {}, [&](const ModeRow& r) {
    ModeRow out = r;
    out.consensus = c.mode[e];
    out.agreement = c.agreement[e];
    if (effects) out.effect_m = first_effect[e];
    ++e;
    row(out);
  }, {});
}

}  // namespace

void StreamModeRows(const std::string& data, const ModeSource& source, const RelationOptions& relation,
                    const SceneOptions& scene_options, const std::function<void(int modes)>& on_modes,
                    const std::function<void(const ModeRow&)>& row,
                    const std::function<void(size_t, size_t, const std::string&, long)>& on_scene) {
  StreamRows(ScenesUnder(data, scene_options), source, relation, scene_options, on_modes, row, on_scene);
}

void StreamModeRows(const std::vector<Scene>& scenes, const ModeSource& source, const RelationOptions& relation,
                    const SceneOptions& scene_options, const std::function<void(int modes)>& on_modes,
                    const std::function<void(const ModeRow&)>& row,
                    const std::function<void(size_t, size_t, const std::string&, long)>& on_scene) {
  StreamRows(ScenesIn(scenes), source, relation, scene_options, on_modes, row, on_scene);
}

void StreamConsensusModeRows(const std::string& data, const std::vector<ModeSource>& sources,
                             const RelationOptions& relation, const SceneOptions& scene_options,
                             const std::function<void(int modes)>& on_modes,
                             const std::function<void(const ModeConsensus&)>& on_runs,
                             const std::function<void(const ModeRow&)>& row,
                             const std::function<void(size_t, size_t, const std::string&, long)>& on_scene) {
  StreamConsensus(ScenesUnder(data, scene_options), sources, relation, scene_options, on_modes, on_runs, row, on_scene);
}

void StreamConsensusModeRows(const std::vector<Scene>& scenes, const std::vector<ModeSource>& sources,
                             const RelationOptions& relation, const SceneOptions& scene_options,
                             const std::function<void(int modes)>& on_modes,
                             const std::function<void(const ModeConsensus&)>& on_runs,
                             const std::function<void(const ModeRow&)>& row,
                             const std::function<void(size_t, size_t, const std::string&, long)>& on_scene) {
  StreamConsensus(ScenesIn(scenes), sources, relation, scene_options, on_modes, on_runs, row, on_scene);
}

std::string ModeCsvHeader(int modes, bool consensus) {
  std::string h = "scene,step,frame,agent,neighbor";
  for (int g = 1; g <= modes; ++g) h += ",p" + std::to_string(g);
  return h + ",mode,distance_m,rel_speed_mps,direction,position,approach,scenario,interaction,effect_m" +
         (consensus ? ",consensus_mode,agreement\n" : "\n");
}

std::string ToCsv(const ModeRow& r) {
  char buf[64];
  std::string s = r.scene + "," + std::to_string(r.step) + "," + std::to_string(r.frame) + "," + std::to_string(r.agent) + "," + std::to_string(r.neighbor);
  for (float p : r.probs) {
    std::snprintf(buf, sizeof buf, ",%.5f", p);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, ",%d,%.4f,%.4f,", r.mode + 1, r.rel.distance_m, r.rel.rel_speed_mps);
  s += buf;
  s += std::string(Name(r.rel.direction)) + "," + Name(r.rel.position) + "," +
       (r.rel.approaching ? "approaching" : "receding") + "," + Name(r.rel.scenario) + "," +
       (r.interaction >= 0 ? Name(static_cast<InteractionType>(r.interaction)) : "-") + ",";
  if (!std::isnan(r.effect_m)) {
    std::snprintf(buf, sizeof buf, "%.5f", r.effect_m);
    s += buf;
  }
  if (r.consensus >= 0) {
    std::snprintf(buf, sizeof buf, ",%d,%.4f", r.consensus + 1, r.agreement);
    s += buf;
  }
  return s + "\n";
}

std::string ToJsonLine(const ModeRow& r) {
  std::ostringstream o;
  o << "{\"scene\":\"" << r.scene << "\",\"step\":" << r.step << ",\"frame\":" << r.frame << ",\"agent\":" << r.agent
    << ",\"neighbor\":" << r.neighbor << ",\"probs\":[";
  for (size_t g = 0; g < r.probs.size(); ++g) o << (g ? "," : "") << r.probs[g];
  o << "],\"mode\":" << r.mode + 1 << ",\"distance_m\":" << r.rel.distance_m << ",\"rel_speed_mps\":" << r.rel.rel_speed_mps
    << ",\"direction\":\"" << Name(r.rel.direction) << "\",\"position\":\"" << Name(r.rel.position)
    << "\",\"approach\":\"" << (r.rel.approaching ? "approaching" : "receding") << "\",\"scenario\":\""
    << Name(r.rel.scenario) << "\",\"interaction\":\""
    << (r.interaction >= 0 ? Name(static_cast<InteractionType>(r.interaction)) : "-") << "\",\"effect_m\":";
  if (std::isnan(r.effect_m)) o << "null";
  else o << r.effect_m;
  if (r.consensus >= 0) o << ",\"consensus_mode\":" << r.consensus + 1 << ",\"agreement\":" << r.agreement;
  o << "}\n";
  return o.str();
}

ModeRow ParseModeCsv(const std::string& line, int modes, const std::string& where, bool consensus) {
  std::vector<std::string> f;
  std::stringstream ss(line);
  for (std::string item; std::getline(ss, item, ',');) f.push_back(item);
  // Through interaction; then effect_m (a trailing blank one is no field to getline), then the consensus.
  const size_t expected = 5 + modes + 8;
  bool effect = false;
  if (consensus) {
    CheckUser(f.size() == expected + 2 || f.size() == expected + 3,
              where + ": expected " + std::to_string(expected + 3) + " columns, found " + std::to_string(f.size()));
    effect = f.size() == expected + 3;
  } else {
    CheckUser(f.size() == expected || f.size() == expected - 1 || f.size() == expected + 1,
              where + ": expected " + std::to_string(expected + 1) + " columns, found " + std::to_string(f.size()));
    effect = f.size() == expected + 1;
  }
  ModeRow r;
  try {
    r.scene = f[0];
    r.step = std::stoi(f[1]);
    r.frame = std::stoi(f[2]);
    r.agent = std::stoi(f[3]);
    r.neighbor = std::stoi(f[4]);
    for (int g = 0; g < modes; ++g) r.probs.push_back(std::stof(f[5 + g]));
    r.mode = std::stoi(f[5 + modes]) - 1;
    r.rel.distance_m = std::stod(f[6 + modes]);
    r.rel.rel_speed_mps = std::stod(f[7 + modes]);
  } catch (const std::exception&) {
    throw UserError(where + ": expected numbers in the step, frame, id, probability and distance columns");
  }
  CheckUser(r.mode >= 0 && r.mode < modes, where + ": mode out of range");
  auto pick = [&](const std::string& v, const auto& names, const char* what) {
    for (size_t k = 0; k < names.size(); ++k)
      if (v == names[k]) return static_cast<int>(k);
    // A damaged field can be very long or binary: quote at most 40 printable characters of it.
    std::string shown;
    for (char c : v.substr(0, 40)) shown += (c >= 32 && c < 127) ? c : '?';
    throw UserError(where + ": unknown " + std::string(what) + " \"" + shown + (v.size() > 40 ? "...\"" : "\""));
  };
  r.rel.direction = static_cast<Direction>(pick(f[8 + modes], kDirectionNames, "direction"));
  r.rel.position = static_cast<Position>(pick(f[9 + modes], kPositionNames, "position"));
  r.rel.approaching = pick(f[10 + modes], std::array<const char*, 2>{"receding", "approaching"}, "approach") == 1;
  r.rel.scenario = static_cast<Scenario>(pick(f[11 + modes], kScenarioNames, "scenario"));
  if (f.size() >= expected && f[12 + modes] != "-") {
    r.interaction = pick(f[12 + modes], kInteractionTypeNames, "interaction");
  }
  if (effect && !f[13 + modes].empty()) {
    size_t used = 0;
    try {
      r.effect_m = std::stod(f[13 + modes], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    CheckUser(used == f[13 + modes].size() && r.effect_m >= 0, where + ": expected a distance in metres or a blank in "
                                                                        "the effect_m column");
  }
  const size_t c = 13 + modes + (effect ? 1 : 0);
  if (consensus) {
    try {
      r.consensus = std::stoi(f[c]) - 1;
      r.agreement = std::stod(f[c + 1]);
    } catch (const std::exception&) {
      throw UserError(where + ": expected numbers in the consensus_mode and agreement columns");
    }
    CheckUser(r.consensus >= 0 && r.consensus < modes, where + ": consensus_mode out of range");
    CheckUser(r.agreement > 0 && r.agreement <= 1, where + ": agreement out of (0, 1]");
  }
  return r;
}

void ReadModeCsv(const std::string& path, const std::function<void(int modes)>& on_modes,
                 const std::function<void(const ModeRow&)>& row) {
  std::istringstream in(ReadTextFile(path, "the modes table"));
  std::string line;
  CheckUser(static_cast<bool>(std::getline(in, line)) && line.rfind("scene,step,frame,agent,neighbor,p1", 0) == 0,
            path + ":1: expected the header of a `modescope modes` CSV");
  int modes = 0;
  while (line.find(",p" + std::to_string(modes + 1) + ",") != std::string::npos) ++modes;
  CheckUser(modes >= 1, path + ":1: no probability columns p1, p2, ...");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string tail = ",consensus_mode,agreement";
  const bool consensus = line.size() > tail.size() && line.compare(line.size() - tail.size(), tail.size(), tail) == 0;
  on_modes(modes);
  for (int lineno = 2; std::getline(in, line); ++lineno) {
    if (!line.empty()) row(ParseModeCsv(line, modes, path + ":" + std::to_string(lineno), consensus));
  }
}

}  // namespace modescope
