// `order-modes`: numbers a checkpoint's modes by the stated rule (analysis/mode_order.h)
// measured on its training split, and stores the order in a copy of the checkpoint.
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "analysis/mode_order.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {

namespace {

nlohmann::json OrderJson(const ModeOrderMeasures& m, const std::vector<int>& order, const std::string& model_path,
                         const std::string& data, const std::string& out) {
  std::vector<int> one_based;
  for (int k : m.new_to_old) one_based.push_back(k + 1);
  nlohmann::json j = {{"model", model_path}, {"data", data}, {"edges", m.edges}, {"scenario_counts_before", m.scenario},
                      {"new_mode_is_old_mode", one_based}, {"stored_network_order", order}, {"out", out}};
  if (m.by_effect) {
    j["rule"] = "null mode first, the others by mean effect";
    j["mean_effect_m_before"] = m.mean_effect_m;
    j["effect_edges_before"] = m.effect_edges;
  }
  return j;
}

void PrintOrder(const ModeOrderMeasures& m, const std::vector<int>& order, const std::string& data,
                const std::string& out) {
  const int g = static_cast<int>(m.scenario.size());
  std::printf("%ld edges of %s\n\nbefore | A | B | C | D | none |%s -> new mode\n", m.edges, data.c_str(),
              m.by_effect ? " mean effect (m), edges |" : "");
  for (int mode = 0; mode < g; ++mode) {
    int now = 0;
    for (int k = 0; k < g; ++k) now = m.new_to_old[k] == mode ? k : now;
    std::printf("mode %d |", mode + 1);
    for (long c : m.scenario[mode]) std::printf(" %ld |", c);
    if (m.by_effect) std::printf(" %.4f, %ld |", m.mean_effect_m[mode], m.effect_edges[mode]);
    std::printf(" %d\n", now + 1);
  }
  std::printf("wrote %s (network order", out.c_str());
  for (int k : order) std::printf(" %d", k + 1);
  std::printf(")\n");
}

}  // namespace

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
  CheckUser(model.Options().UsesModes(), model_path + ": variant " + Name(model.Options().variant) + " has no modes to order");
  if (data.empty()) {
    if (set.empty()) set = model.Info().train_set;
    CheckUser(!set.empty(), model_path + ": the checkpoint names no training set; give --set or --data");
    data = data_root + "/" + set + "/train";
  }
  const auto files = ListSceneFiles(data);
  const ModeOrderMeasures m = MeasureModeOrder(model, files, stride, [&](size_t i, const std::string& name, long here) {
    std::fprintf(stderr, "order-modes: [%zu/%zu] %s: %ld edges\n", i + 1, files.size(), name.c_str(), here);
  });
  CheckUser(m.edges > 0, data + ": no edges to measure the modes on");
  const std::vector<int> stored = model.Options().mode_order;
  const std::vector<int> order = ComposeModeOrder(stored, m.new_to_old);
  model.SetModeOrder(order);
  model.Save(out);

  if (args.count("json")) std::cout << OrderJson(m, order, model_path, data, out).dump(2) << "\n";
  else PrintOrder(m, order, data, out);
  return 0;
}

}  // namespace modescope
