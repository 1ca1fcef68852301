// `agree`: how far several models' modes agree on the same edges.
#include <algorithm>
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <memory>

#include "model/compute_threads.h"
#include "analysis/agreement_table.h"
#include "analysis/edges_that_matter.h"
#include "analysis/reference_partition.h"
#include "analysis/shared_edges.h"
#include "base/atomic_file.h"
#include "base/user_error.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {

int RunAgree(int argc, char** argv) {
  cxxopts::Options opts("modescope agree",
                        "Agreement of two or more models' per-edge modes on the same edges (the first model's "
                        "neighbourhood rule): per pair, the adjusted Rand index, normalised mutual information, the best "
                        "relabelling of the second model's modes onto the first's, the agreement under it, and the "
                        "confusion matrix. Models with different mode counts get ARI, NMI and the confusion matrix, and a "
                        "many-to-one relabelling (each of the second model's modes onto the first model's mode it overlaps "
                        "most).");
  std::vector<std::string> model_paths;
  std::string data, neighborhood, out, reference_fit;
  std::vector<uint64_t> reference_seeds;
  opts.add_options()
      ("model", "checkpoint (give it two or more times)", cxxopts::value(model_paths))
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the first model's)",
       cxxopts::value(neighborhood))
      ("reference", "also compare with the reference partition: k-means on the standardised edge descriptors "
       "[dp, dv], fitted on this file or folder (a training split; docs/MODES.md)", cxxopts::value(reference_fit))
      ("reference-seed", "the reference's k-means seed (default 1; give it several times for one reference per seed)",
       cxxopts::value(reference_seeds))
      ("reference-frame", "the reference's descriptors: world ([dp, dv]) or agent (distance, bearing, relative "
       "heading, closing speed)", cxxopts::value<std::string>()->default_value("world"))
      ("min-effect", "also compare each pair of models on the edges that move the forecast by at least METRES under "
                     "both (each edge's own effect, the modes table's effect_m); 0: all edges only",
       cxxopts::value<double>()->default_value("0.05"))
      ("json", "print JSON")
      ("out", "also write the output to FILE", cxxopts::value(out))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {"modescope agree --model runs/zara1-s1/best.pt --model runs/zara1-s2/best.pt "
                             "--data assets/data/eth_ucy/zara1/test"}))
    return 0;
  CheckUser(reference_fit.empty() || !model_paths.empty(), "agree: --reference needs a --model (its edges are compared)");
  CheckUser(model_paths.size() + (reference_fit.empty() ? 0 : std::max<size_t>(1, reference_seeds.size())) >= 2,
            "agree: expected two or more --model checkpoints (or one with --reference), got " +
                std::to_string(model_paths.size()) + " (modescope agree --help)");
  CheckUser(!data.empty(), "agree: --data FILE|FOLDER is required");
  const double min_effect = args["min-effect"].as<double>();
  CheckMinEffect(min_effect);
  SetComputeThreads(1);
  std::vector<Predictor> models;
  for (const std::string& p : model_paths) models.push_back(Predictor::Load(p));
  std::vector<const Predictor*> ptrs;
  for (const Predictor& m : models) ptrs.push_back(&m);
  const std::vector<Scene> scenes = LoadScenes(data);
  std::unique_ptr<Neighborhood> rule;
  if (!neighborhood.empty()) rule = std::make_unique<Neighborhood>(Neighborhood::Parse(neighborhood));
  std::vector<ReferencePartition> references;
  std::vector<std::string> names = model_paths;
  std::vector<int> counts;
  for (const Predictor& m : models) counts.push_back(m.Options().modes);
  if (!reference_fit.empty()) {
    const Neighborhood fit_rule = rule ? *rule : models[0].Options().neighborhood;  // the edges the labels are compared on
    if (reference_seeds.empty()) reference_seeds.push_back(1);
    const ReferenceFrame frame = ParseReferenceFrame(args["reference-frame"].as<std::string>(), "--reference-frame");
    const auto descriptors = EdgeDescriptors(LoadScenes(reference_fit), fit_rule, frame);
    for (uint64_t seed : reference_seeds) {
      references.push_back(FitReferencePartition(descriptors, models[0].Options().modes, seed, frame));
      names.push_back("reference (k-means on " + reference_fit + ", " + Name(frame) + " frame, seed " +
                      std::to_string(seed) + ")");
      counts.push_back(references.back().Modes());
    }
  }
  const SharedEdgeModes shared = ModesOnSharedEdges(
      ptrs, model_paths, scenes, rule.get(),
      [](const std::string& name, long n) { std::fprintf(stderr, "agree: %s: %ld edges\n", name.c_str(), n); },
      references, min_effect > 0);
  CheckUser(shared.edges > 0, data + ": no edges (fewer than two pedestrians at every step?)");
  AgreementTable table = CompareLabellings(shared, names, counts, min_effect);
  table.data = data;
  table.scenes = scenes.size();
  table.neighborhood = rule ? rule->ToString() : models[0].Options().neighborhood.ToString();
  const std::string output = args.count("json") ? ToJson(table) : ToMarkdown(table);
  std::cout << output;
  if (!out.empty()) WriteFileAtomically(out, output);
  return 0;
}

}  // namespace modescope
