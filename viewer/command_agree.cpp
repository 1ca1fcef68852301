// `agree`: how far several models' modes agree on the same edges.
#include <algorithm>
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/mode_agreement.h"
#include "analysis/reference_partition.h"
#include "analysis/shared_edges.h"
#include "model/atomic_file.h"
#include "model/user_error.h"
#include "viewer/commands.h"

namespace modescope {

int RunAgree(int argc, char** argv) {
  cxxopts::Options opts("modescope agree",
                        "Agreement of two or more models' per-edge modes on the same edges (the first model's "
                        "neighbourhood rule): per pair, the adjusted Rand index, normalised mutual information, the best "
                        "relabelling of the second model's modes onto the first's, the agreement under it, and the "
                        "confusion matrix.");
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
      ("json", "print JSON")
      ("out", "also write the output to FILE", cxxopts::value(out))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  const char* example =
      "\nExample: modescope agree --model runs/zara1-s1/best.pt --model runs/zara1-s2/best.pt "
      "--data assets/data/eth_ucy/zara1/test\n"
      "Models with different mode counts get ARI, NMI and the confusion matrix, and a many-to-one relabelling "
      "(each of the second model's modes onto the first model's mode it overlaps most).\n";
  if (args.count("help")) {
    std::cout << opts.help() << example;
    return 0;
  }
  CheckUser(reference_fit.empty() || !model_paths.empty(), "agree: --reference needs a --model (its edges are compared)");
  CheckUser(model_paths.size() + (reference_fit.empty() ? 0 : std::max<size_t>(1, reference_seeds.size())) >= 2,
            "agree: expected two or more --model checkpoints (or one with --reference), got " +
                std::to_string(model_paths.size()) + " (modescope agree --help)");
  CheckUser(!data.empty(), "agree: --data FILE|FOLDER is required");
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
    Neighborhood fit_rule;  // the edges the labels are compared on
    fit_rule.kind = models[0].Options().neighborhood.kind;
    fit_rule.radius_m = models[0].Options().neighborhood.radius_m;
    if (rule) fit_rule = *rule;
    if (reference_seeds.empty()) reference_seeds.push_back(1);
    const auto descriptors = EdgeDescriptors(LoadScenes(reference_fit), fit_rule);
    for (uint64_t seed : reference_seeds) {
      references.push_back(FitReferencePartition(descriptors, models[0].Options().modes, seed));
      names.push_back("reference (k-means on " + reference_fit + ", seed " + std::to_string(seed) + ")");
      counts.push_back(references.back().Modes());
    }
  }
  const SharedEdgeModes shared = ModesOnSharedEdges(
      ptrs, model_paths, scenes, rule.get(),
      [](const std::string& name, long n) { std::fprintf(stderr, "agree: %s: %ld edges\n", name.c_str(), n); },
      references);
  CheckUser(shared.edges > 0, data + ": no edges (fewer than two pedestrians at every step?)");

  nlohmann::json pairs = nlohmann::json::array();
  std::ostringstream text;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%ld shared edges of %zu scene(s), %zu labellings\n\n", shared.edges, scenes.size(),
                names.size());
  text << buf << "| A | B | ARI | NMI | agreement after relabelling | B's modes -> A's |\n|---|---|---|---|---|---|\n";
  std::ostringstream confusions;
  for (size_t a = 0; a < names.size(); ++a) {
    for (size_t b = a + 1; b < names.size(); ++b) {
      const int ga = counts[a], gb = counts[b];
      const Contingency c = CrossTabulate(shared.modes[a], ga, shared.modes[b], gb);
      const double ari = AdjustedRandIndex(c), nmi = NormalizedMutualInformation(c);
      const Relabelling r = BestRelabelling(c);
      std::string map;
      std::vector<int> map_1based;
      for (int m = 0; m < gb; ++m) {
        map += (m ? ", " : "") + std::to_string(m + 1) + "->" + std::to_string(r.second_to_first[m] + 1);
        map_1based.push_back(r.second_to_first[m] + 1);
      }
      if (!r.one_to_one) map += " (many-to-one)";
      std::snprintf(buf, sizeof buf, "| %zu | %zu | %.3f | %.3f | %.1f%% | %s |\n", a + 1, b + 1, ari, nmi,
                    100 * r.agreement, map.c_str());
      text << buf;
      confusions << "\nConfusion, rows: modes of A = " << names[a] << ", columns: modes of B = " << names[b]
                 << "\n\n| A \\ B |";
      for (int m = 0; m < gb; ++m) confusions << " " << m + 1 << " |";
      confusions << "\n|---|";
      for (int m = 0; m < gb; ++m) confusions << "---|";
      confusions << "\n";
      for (int m = 0; m < ga; ++m) {
        confusions << "| " << m + 1 << " |";
        for (long v : c[m]) confusions << " " << v << " |";
        confusions << "\n";
      }
      pairs.push_back({{"a", names[a]}, {"b", names[b]}, {"ari", ari}, {"nmi", nmi},
                       {"agreement_after_relabelling", r.agreement}, {"one_to_one", r.one_to_one},
                       {"b_mode_to_a_mode", map_1based}, {"confusion", c}});
    }
  }
  text << "\nLabellings:\n";
  for (size_t i = 0; i < names.size(); ++i) text << "  " << i + 1 << ": " << names[i] << "\n";
  text << confusions.str();
  std::string output;
  if (args.count("json")) {
    nlohmann::json j = {{"data", data}, {"edges", shared.edges}, {"models", names}, {"pairs", pairs},
                        {"neighborhood", rule ? rule->ToString() : models[0].Options().neighborhood.ToString()}};
    output = j.dump(2) + "\n";
  } else {
    output = text.str();
  }
  std::cout << output;
  if (!out.empty()) WriteFileAtomically(out, output);
  return 0;
}

}  // namespace modescope
