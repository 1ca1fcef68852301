// `effects`: what each mode does to the agent's forecast (analysis/mode_effects.h), the model's
// own answer: every edge held in each mode against the neighbour left out, in the agent's frame.
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>

#include "analysis/mode_effects.h"
#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "renderer/figure_file.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/effects_figure.h"
#include "viewer/scene_flags.h"

namespace modescope {

namespace {

// effects.json, .md, .csv (their text given, in that order) and the figure as PNG and SVG, in a folder
// that lands whole or not at all.
void WriteEffectsFolder(const std::string& out, const ModeEffects& effects, const std::vector<std::string>& texts,
                        const std::string& title) {
  OutputFolder folder(out);
  WriteFileAtomically(folder.File("effects.json"), texts[0]);
  WriteFileAtomically(folder.File("effects.md"), texts[1]);
  WriteFileAtomically(folder.File("effects.csv"), texts[2]);
  for (const char* f : {"effects.png", "effects.svg"})
    WriteFigure(folder.File(f), 960, 600, 1.0f, [&](Canvas& c) { DrawEffectsFigure(c, effects, title); });
  folder.Commit();
}

}  // namespace

int RunEffects(int argc, char** argv) {
  cxxopts::Options opts("modescope effects",
                        "What each mode does to the forecast: for every agent-neighbour edge at each window's last "
                        "observed step, the agent's single forecast with the edge held in each mode and with the "
                        "neighbour left out (the other agents keep the model's joint forecast). Per mode, the mean "
                        "effect on the final position and along the path, split into away from the neighbour, along "
                        "the agent's heading and sideways, with 95 % intervals from resampled agent-neighbour tracks; "
                        "per scenario and per TrajNet++ interaction type; and labels by effect.");
  std::string model_path, data, out;
  EffectsOptions o;
  SceneFlags scene;
  opts.add_options()
      ("model", "checkpoint (v1 or v3: discrete modes)", cxxopts::value(model_path))
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("json", "print JSON instead of Markdown")
      ("out", "also write effects.md, effects.json, effects.csv (one row per edge), effects.png and effects.svg to DIR",
       cxxopts::value(out))
      ("nothing", "a final effect under this many metres does nothing", cxxopts::value(o.nothing_m)->default_value("0.05"))
      ("resamples", "bootstrap resamples of whole agent-neighbour tracks",
       cxxopts::value(o.bootstrap.resamples)->default_value("1000"))
      ("seed", "seed of the bootstrap", cxxopts::value(o.bootstrap.seed)->default_value("1"))
      ("h,help", "show this help");
  AddSceneFlags(opts, scene);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {"modescope effects --model assets/models/zara1-v1.pt --data assets/data/eth_ucy/zara1/test",
                             "modescope effects --model M --data D --out out/effects --json"}))
    return 0;
  CheckUser(!model_path.empty(), "effects: --model FILE is required");
  CheckUser(!data.empty(), "effects: --data FILE|FOLDER is required");
  o.Check();
  SetComputeThreads(1);
  const Predictor model = Predictor::Load(model_path);
  const std::vector<Scene> scenes = LoadScenes(data, SceneOptionsOf(scene));
  ModeEffectsBuilder builder(model.Options().modes, o);
  const ColumnTable<EffectRow> columns = EffectTableColumns(model.Options().modes);
  std::string csv = CsvHeader(columns);
  ForEachEffectRow(
      model, scenes, o,
      [&](const EffectRow& r) {
        builder.Add(r);
        if (!out.empty()) csv += CsvLine(columns, r);
      },
      [](size_t i, size_t n, const std::string& name, long edges) {
        std::fprintf(stderr, "effects: scene %zu of %zu (%s): %ld edges\n", i + 1, n, name.c_str(), edges);
      });
  const ModeEffects effects = builder.Finish();
  CheckUser(effects.edges > 0, data + ": no edges (no window with two agents within the model's rule)");
  const std::string json = ToJson(effects), md = ToMarkdown(effects);
  std::cout << (args.count("json") ? json : md);
  if (!out.empty()) {
    WriteEffectsFolder(out, effects, {json, md, csv}, "What each mode does: " + model_path);
    std::fprintf(stderr, "effects: %ld edges -> %s/effects.md\n", effects.edges, out.c_str());
  }
  return 0;
}

}  // namespace modescope
