// `rate-check`: does the model's social loss see its own partition? The rate reduction of the
// model's modes against random partitions with the same counts (analysis/rate_reduction_check.h).
#include <cxxopts.hpp>
#include <iostream>
#include <memory>

#include "analysis/rate_reduction_check.h"
#include "base/atomic_file.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {

int RunRateCheck(int argc, char** argv) {
  cxxopts::Options opts("modescope rate-check",
                        "Per step of the data, the coding-rate reduction R - R_c of the model's own mode partition of "
                        "the step's edges against random partitions with the same mode counts: in the feature the "
                        "model's social loss uses and in one that does not depend on the mode (the mean of each "
                        "edge's G slices). Prints each mean, their ratio and its 95 % bootstrap interval over steps.");
  std::string model_path, data, neighborhood, out;
  RateCheckOptions o;
  opts.add_options()
      ("model", "checkpoint", cxxopts::value(model_path))
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("partitions", "random partitions per step", cxxopts::value(o.partitions)->default_value("10"))
      ("seed", "seed of the random partitions and the bootstrap", cxxopts::value(o.seed)->default_value("1"))
      ("resamples", "bootstrap resamples over steps", cxxopts::value(o.resamples)->default_value("1000"))
      ("eps2", "coding-rate distortion epsilon^2 (default: the model's)", cxxopts::value<double>())
      ("neighborhood", "radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)",
       cxxopts::value(neighborhood))
      ("json", "print JSON")
      ("out", "also write the output to FILE", cxxopts::value(out))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope rate-check --model assets/models/zara1-v1.pt --data assets/data/eth_ucy/zara1/test"}))
    return 0;
  CheckUser(!model_path.empty(), "rate-check: --model FILE is required");
  CheckUser(!data.empty(), "rate-check: --data FILE|FOLDER is required");
  SetComputeThreads(1);
  const Predictor model = Predictor::Load(model_path);
  o.eps2 = args.count("eps2") ? args["eps2"].as<double>() : model.Options().eps2;
  std::unique_ptr<Neighborhood> rule;
  if (!neighborhood.empty()) rule = std::make_unique<Neighborhood>(Neighborhood::Parse(neighborhood));
  const RateCheck c = CheckRateReduction(model, LoadScenes(data), rule.get(), o);
  CheckUser(c.steps > 0, data + ": no step with two or more edges");
  const std::string output = args.count("json") ? ToJson(c) : ToMarkdown(c);
  std::cout << output;
  if (!out.empty()) WriteFileAtomically(out, output);
  return 0;
}

}  // namespace modescope
