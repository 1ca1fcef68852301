// `neighborhoods`: radius and Voronoi neighbourhood rules side by side.
#include <cxxopts.hpp>
#include <iostream>
#include <memory>
#include <sstream>

#include "analysis/neighborhood_compare.h"
#include "analysis/rule_accuracy.h"
#include "base/atomic_file.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {

int RunNeighborhoods(int argc, char** argv) {
  cxxopts::Options opts("modescope neighborhoods", "Compares neighbourhood rules on a file or folder: neighbours per "
                                                   "agent, Jaccard overlap of the edge sets, modes under each rule and, with a "
                                                   "model, its ADE/FDE when its rollouts use each rule.");
  std::string data, model_path, rules_text = "radius:4,voronoi,voronoi+radius:4", out;
  int k = 20;
  uint64_t seed = 1;
  opts.add_options()
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("model", "checkpoint (for the mode distribution under each rule)", cxxopts::value(model_path))
      ("rules", "comma-separated rules; the first is the reference of the overlap", cxxopts::value(rules_text)->default_value(rules_text))
      ("out", "write the Markdown table to FILE", cxxopts::value(out))
      ("k", "samples per window for the ADE/FDE (0: skip them)", cxxopts::value(k)->default_value("20"))
      ("seed", "sampling seed", cxxopts::value(seed)->default_value("1"))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope neighborhoods --data assets/data/eth_ucy/zara1/test --model assets/models/zara1-v1.pt"}))
    return 0;
  CheckUser(!data.empty(), "neighborhoods: --data is required");
  std::vector<Neighborhood> rules;
  std::stringstream ss(rules_text);
  for (std::string item; std::getline(ss, item, ',');) rules.push_back(Neighborhood::Parse(item));
  CheckUser(!rules.empty(), "--rules: expected at least one rule");
  CheckUser(k >= 0, "--k: expected 0 or more samples, got " + std::to_string(k));
  SetComputeThreads(1);
  std::unique_ptr<Predictor> model;
  if (!model_path.empty()) model = std::make_unique<Predictor>(Predictor::Load(model_path));
  const auto summary = CompareNeighborhoods(LoadScenes(data), rules, model.get());
  std::vector<RuleAccuracy> accuracy;
  if (model && k > 0) {
    std::cerr << "neighborhoods: ADE/FDE with K = " << k << " under " << rules.size() << " rules\n";
    accuracy = AccuracyUnderRules(*model, BuildFolderWindows(data, model->Options().window), rules, k, seed);
  }
  const std::string md = NeighborhoodTableMarkdown(summary, accuracy);
  std::cout << md;
  if (!out.empty()) WriteFileAtomically(out, md);
  return 0;
}

}  // namespace modescope
