// `order-modes`: numbers a checkpoint's modes by the stated rule (analysis/mode_order.h)
// measured on its training split, and stores the order in a copy of the checkpoint.
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/frame_modes.h"
#include "analysis/mode_order.h"
#include "analysis/relation.h"
#include "base/user_error.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {

int RunOrderModes(int argc, char** argv) {
  cxxopts::Options opts("modescope order-modes",
                        "Renumber a model's modes by one rule for every model (docs/MODEL.md, \"Mode order\"): the last "
                        "mode is the one most concentrated in scenario A, the one before it of the rest the most "
                        "concentrated in B, the others by their share of all edges. A model with a null mode "
                        "(train --null-mode) keeps it as mode 1 and orders the others by their edges' mean effect as "
                        "modelled, smallest first. Measured on the training split; "
                        "the order is stored in the written checkpoint. A pure relabelling: futures do not change.");
  std::string model_path, set, data, out, data_root = AssetsDir() + "/data/eth_ucy";
  int stride = 1;
  opts.add_options()
      ("model", "checkpoint", cxxopts::value(model_path))
      ("set", "measure on SET/train (default: the set the checkpoint was trained on)", cxxopts::value(set))
      ("data", "or: measure on this file or folder", cxxopts::value(data))
      ("data-root", "folder holding the sets", cxxopts::value(data_root))
      ("stride", "use every Nth step of each scene (faster on large splits)", cxxopts::value(stride)->default_value("1"))
      ("out", "write the reordered checkpoint to FILE (may be --model itself)", cxxopts::value(out))
      ("json", "print JSON")
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope order-modes --model runs/zara1/best.pt --out zara1-v1.pt"}))
    return 0;
  CheckUser(!model_path.empty(), "order-modes: --model FILE is required");
  CheckUser(!out.empty(), "order-modes: --out FILE is required");
  CheckUser(stride >= 1, "--stride: expected at least 1");
  CheckUser(set.empty() || data.empty(), "order-modes: give --set or --data, not both");
  SetComputeThreads(1);
  Predictor model = Predictor::Load(model_path);
  CheckUser(model.Options().UsesModes(), model_path + ": variant " + model.Options().variant + " has no modes to order");
  if (data.empty()) {
    if (set.empty()) set = model.Info().train_set;
    CheckUser(!set.empty(), model_path + ": the checkpoint names no training set; give --set or --data");
    data = data_root + "/" + set + "/train";
  }
  const int g = model.Options().modes;
  const bool by_effect = model.Options().null_mode;
  std::vector<std::array<long, 5>> scenario(g, std::array<long, 5>{});
  std::vector<double> effect_sum(g, 0.0);
  std::vector<long> effect_edges(g, 0);
  const auto files = ListSceneFiles(data);
  long edges = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const Scene scene = LoadScene(files[i]);
    long here = 0;
    for (int step = 0; step < scene.num_steps; step += stride) {
      if (scene.present[step].size() < 2) continue;
      const FrameModes fm = ModesAtStep(model, scene, step);
      for (const EdgeMode& e : fm.edges) {
        const Relation r = Relate(fm.pos_m[e.agent], fm.offset_m[e.agent], fm.pos_m[e.neighbor], fm.offset_m[e.neighbor],
                                  scene.options.step_s);
        ++scenario[e.mode][static_cast<int>(r.scenario)];
        ++here;
      }
    }
    if (by_effect) AddEffectsPerMode(model, scene, stride, effect_sum, effect_edges);
    edges += here;
    std::fprintf(stderr, "order-modes: [%zu/%zu] %s: %ld edges\n", i + 1, files.size(), scene.name.c_str(), here);
  }
  CheckUser(edges > 0, data + ": no edges to measure the modes on");
  std::vector<double> mean_effect(g, 0.0);
  for (int m = 0; m < g; ++m) mean_effect[m] = effect_edges[m] > 0 ? effect_sum[m] / effect_edges[m] : 0.0;
  int null_reported = -1;
  for (int k = 0; by_effect && k < g; ++k)
    if (model.Options().NetworkMode(k) == model.Options().NullNetworkMode()) null_reported = k;
  const std::vector<int> new_to_old =
      by_effect ? NullFirstModeOrder(null_reported, mean_effect, effect_edges) : CanonicalModeOrder(scenario);
  const std::vector<int> stored = model.Options().mode_order;
  const std::vector<int> order = ComposeModeOrder(stored, new_to_old);
  model.SetModeOrder(order);
  model.Save(out);

  if (args.count("json")) {
    std::vector<int> one_based;
    for (int m : new_to_old) one_based.push_back(m + 1);
    nlohmann::json j = {{"model", model_path}, {"data", data}, {"edges", edges}, {"scenario_counts_before", scenario},
                        {"new_mode_is_old_mode", one_based}, {"stored_network_order", order}, {"out", out}};
    if (by_effect) {
      j["rule"] = "null mode first, the others by mean effect";
      j["mean_effect_m_before"] = mean_effect;
      j["effect_edges_before"] = effect_edges;
    }
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("%ld edges of %s\n\nbefore | A | B | C | D | none |%s -> new mode\n", edges, data.c_str(),
              by_effect ? " mean effect (m), edges |" : "");
  for (int m = 0; m < g; ++m) {
    int now = 0;
    for (int k = 0; k < g; ++k) now = new_to_old[k] == m ? k : now;
    std::printf("mode %d |", m + 1);
    for (long c : scenario[m]) std::printf(" %ld |", c);
    if (by_effect) std::printf(" %.4f, %ld |", mean_effect[m], effect_edges[m]);
    std::printf(" %d\n", now + 1);
  }
  std::printf("wrote %s (network order", out.c_str());
  for (int m : order) std::printf(" %d", m + 1);
  std::printf(")\n");
  return 0;
}

}  // namespace modescope
