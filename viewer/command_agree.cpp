// `agree`: how far several models' modes agree on the same edges.
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>

#include "analysis/agreement_request.h"
#include "base/atomic_file.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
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
  AgreementRequest r;
  std::string out;
  opts.add_options()
      ("model", "checkpoint (give it two or more times)", cxxopts::value(r.model_paths))
      ("data", "trajectory file or folder", cxxopts::value(r.data))
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the first model's)",
       cxxopts::value(r.neighborhood))
      ("reference", "also compare with the reference partition: k-means on the standardised edge descriptors "
       "[dp, dv], fitted on this file or folder (a training split; docs/MODES.md)", cxxopts::value(r.reference_fit))
      ("reference-seed", "the reference's k-means seed (default 1; give it several times for one reference per seed)",
       cxxopts::value(r.reference_seeds))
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
  r.min_effect_m = args["min-effect"].as<double>();
  r.reference_frame = ParseReferenceFrame(args["reference-frame"].as<std::string>(), "--reference-frame");
  SetComputeThreads(1);
  const AgreementTable table = MeasureAgreement(
      r, [](const std::string& name, long n) { std::fprintf(stderr, "agree: %s: %ld edges\n", name.c_str(), n); });
  const std::string output = args.count("json") ? ToJson(table) : ToMarkdown(table);
  std::cout << output;
  if (!out.empty()) WriteFileAtomically(out, output);
  return 0;
}

}  // namespace modescope
