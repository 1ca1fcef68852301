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

}  // namespace modescope
