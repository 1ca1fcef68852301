#include "viewer/stats_job.h"

#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "analysis/edges_that_matter.h"
#include "analysis/mode_consensus.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_outcomes.h"
#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "viewer/mode_flags.h"
#include "viewer/stats_charts.h"

namespace modescope {

void StatsJob::Check() const {
  CheckUser(!out.empty(), "stats: --out DIR is required");
  CheckChartFormat(format);
  CheckUser(modes_csv.empty() != data.empty(), "stats: give --modes FILE, or --data with --model");
  CheckUser(modes_csv.empty() || models.empty(), "stats: give --modes FILE, or --data with --model");
  CheckUser(data.empty() || !models.empty(), "stats: --data needs --model");
  relation.Check();
  stats.Check();
  CheckUser(min_agreement > 0 && min_agreement <= 1, "--min-agreement: expected a share in (0, 1]");
  CheckMinEffect(min_effect_m);
}

void WriteStats(const StatsJob& job) {
  job.Check();
  EdgeEffectCounts effect_counts;
  effect_counts.min_effect_m = job.min_effect_m;
  const bool by_effect = effect_counts.min_effect_m > 0;
  ModeSource source = job.source;
  source.min_effect_m = effect_counts.min_effect_m;
  // One builder for all edges; with a consensus, each edge counts in its consensus mode and a second
  // builder takes the agreed edges only.
  std::unique_ptr<ModeStatsBuilder> all, agreed, matter;
  // With the data at hand, what follows each mode in it (analysis/mode_outcomes.h).
  std::unique_ptr<ModeOutcomesBuilder> outcomes;
  std::vector<Scene> scenes;
  std::map<std::string, const Scene*> scene_named;
  if (!job.data.empty()) scenes = LoadScenes(job.data, job.scene);
  for (const Scene& sc : scenes) scene_named[sc.name] = &sc;
  // One model with the data: every edge's effects in one pass, before the rows, which take their
  // effect_m from it (the effects tables and the rows' effect_m would otherwise be two passes).
  const bool one_model = !scenes.empty() && job.models.size() == 1;
  std::optional<Predictor> effects_model;
  std::optional<ModeEffects> effects, effects_matter;
  std::vector<OwnEffects> own;
  std::map<std::string, size_t> scene_index;
  for (size_t i = 0; i < scenes.size(); ++i) scene_index[scenes[i].name] = i;
  if (!scenes.empty()) SetComputeThreads(1);  // once, before any LibTorch work
  if (one_model) {
    effects_model = Predictor::Load(job.models[0]);
    {
      std::fprintf(stderr, "stats: effects of every edge (modescope effects)\n");
      EffectsOptions eo;
      eo.relation = job.relation;
      eo.bootstrap = job.stats.bootstrap;
      // Every edge's effects, and (--min-effect) those of the edges that matter apart.
      ModeEffectsBuilder every(effects_model->Options().modes, eo), mattering(effects_model->Options().modes, eo);
      own.assign(1, OwnEffects{});
      ForEachEffectRow(
          *effects_model, scenes, eo,
          [&](const EffectRow& row) {
            every.Add(row);
            own.back().Add(row);
            if (by_effect && row.effect.back().final_m >= effect_counts.min_effect_m) mattering.Add(row);
          },
          [&](size_t i, size_t n, const std::string&, long) {
            if (i + 1 < n) own.emplace_back();
          });
      own.resize(scenes.size());
      effects = every.Finish();
      effects_matter = mattering.Finish();
    }
  }
  bool consensus = false;
  long edges = 0;
  auto start = [&](int modes) {
    all = std::make_unique<ModeStatsBuilder>(modes, job.stats);
    agreed = std::make_unique<ModeStatsBuilder>(modes, job.stats);
    matter = std::make_unique<ModeStatsBuilder>(modes, job.stats);
    if (!scenes.empty()) outcomes = std::make_unique<ModeOutcomesBuilder>(modes, job.stats.bootstrap, job.relation.standing_mps);
  };
  auto add = [&](const ModeRow& r) {
    ++edges;
    ModeRow c = r;
    if (!own.empty()) c.effect_m = own[scene_index.at(r.scene)].At(r.step, r.agent, r.neighbor);
    if (r.consensus >= 0) {
      consensus = true;
      c.mode = r.consensus;
      if (r.agreement >= job.min_agreement - 1e-9) agreed->Add(c);
    }
    all->Add(c);
    if (by_effect) {
      effect_counts.Add(c.effect_m);
      if (effect_counts.Matters(c.effect_m)) matter->Add(c);
    }
    if (outcomes) outcomes->Add(*scene_named.at(c.scene), c);
  };
  if (!job.modes_csv.empty()) {
    // Rows carry their step: transitions join an edge's rows at consecutive steps.
    ReadModeCsv(job.modes_csv, start, add);
  } else {
    if (job.models.size() == 1) {
      source.model_path = job.models[0];
      source.effects = false;  // effect_m from the effects pass above
      StreamModeRows(scenes, source, job.relation, job.scene, start, add, ScenesProgress);
    } else {
      StreamConsensusModeRows(scenes, SourcesOf(source, job.models), job.relation, job.scene, start,
                              [&](const ModeConsensus& c) { PrintConsensus(c, job.models); }, add, ScenesProgress);
    }
    CheckUser(edges > 0, job.data + ": no edges");
  }
  const ModeStats stats = all->Finish();
  OutputFolder folder(job.out);  // the tables and charts land together or not at all
  const std::string md = WriteModeStats(stats, folder.path());
  WriteStatsCharts(stats, folder.path(), job.format);
  if (outcomes) {
    const ModeOutcomes o = outcomes->Finish();
    std::string all_md = md + "\n" + ToMarkdown(o);
    WriteFileAtomically(folder.File("outcomes.json"), ToJson(o));
    WriteFileAtomically(folder.File("outcomes.md"), ToMarkdown(o));
    if (effects) {
      // One model: what each mode does to its forecast, and the labels by effect beside the scenarios'.
      const ModeEffects& e = *effects;
      const ModeEffects& em = *effects_matter;
      const bool matter_labels = by_effect && em.edges > 0;
      if (e.edges > 0) {
        WriteFileAtomically(folder.File("effects.json"), ToJson(e));
        WriteFileAtomically(folder.File("effects.md"), ToMarkdown(e));
        all_md += std::string("\n## Labels by scenario and by effect\n\n| mode | by scenario | by effect |") +
                  (matter_labels ? " by effect, on the edges that matter |" : "") +
                  " held in every mode (a second view) |\n|---|---|---|" + (matter_labels ? "---|" : "") + "---|\n";
        for (int g = 0; g < e.modes; ++g)
          all_md += "| " + std::to_string(g + 1) + " | " + stats.labels[g] + " | " + e.labels[g] + " | " +
                    (matter_labels ? em.labels[g] + " | " : "") + e.held_labels[g] + " |\n";
        all_md += "\nBy effect: " + std::string(kEffectLabelRule) + " (effects.md).\n";
      }
      if (by_effect && e.edges > 0) {
        std::filesystem::create_directories(folder.path() + "/matter");
        WriteFileAtomically(folder.File("matter/effects.json"), ToJson(em));
        WriteFileAtomically(folder.File("matter/effects.md"), ToMarkdown(em));
      }
    }
    WriteFileAtomically(folder.File("stats.md"), all_md);
  }
  if (by_effect && effect_counts.matter + effect_counts.nothing > 0) {
    const ModeStats on_matter = matter->Finish();
    const std::string sub = folder.path() + "/matter";
    std::filesystem::create_directories(sub);
    WriteModeStats(on_matter, sub);
    WriteStatsCharts(on_matter, sub, job.format);
    const std::string side = SideBySideMarkdown(stats, on_matter, effect_counts);
    WriteFileAtomically(folder.File("stats.md"), ReadTextFile(folder.File("stats.md"), "stats.md") + "\n" + side);
    std::fprintf(stderr, "stats: %ld of %ld edges matter (effect >= %.3f m), %ld unmeasured -> %s/matter/stats.md\n",
                 effect_counts.matter, stats.edges, effect_counts.min_effect_m, effect_counts.unknown, job.out.c_str());
  }
  if (consensus) {
    const ModeStats on_agreed = agreed->Finish();
    const std::string sub = folder.path() + "/agreed";
    std::filesystem::create_directories(sub);
    WriteModeStats(on_agreed, sub);
    WriteStatsCharts(on_agreed, sub, job.format);
    std::fprintf(stderr, "stats: consensus modes; %ld of %ld edges agreed by at least %.0f %% of the runs -> %s/agreed/stats.md\n",
                 on_agreed.edges, stats.edges, 100 * job.min_agreement, job.out.c_str());
  }
  folder.Commit();
  std::cerr << "stats: " << stats.edges << " edges -> " << job.out << "/stats.md\n";
}

}  // namespace modescope
