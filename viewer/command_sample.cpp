// `sample`: parses and calls WriteSamples (viewer/sample_output.h).
#include <cxxopts.hpp>

#include "base/user_error.h"
#include "model/compute_threads.h"
#include "model/predictor.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/model_flags.h"
#include "viewer/sample_output.h"

namespace modescope {

int RunSample(int argc, char** argv) {
  cxxopts::Options opts("modescope sample", "Sampled futures of every agent of the window whose observation ends at "
                                            "frame F, as JSON (metres, world frame); or, as predictions (CSV or TrajNet++ ndjson), of that "
                                            "window or of every window of --data (eval's draws: eval --predictions "
                                            "scores them as eval --model does).");
  std::string model_path, data, out, format = "json";
  int frame = 0, k = 20;
  uint64_t seed = 1;
  opts.add_options()
      ("model", "checkpoint", cxxopts::value(model_path))
      ("data", "trajectory file (a file or folder with --format csv)", cxxopts::value(data))
      ("frame", "frame id of the last observed step (--format csv without it: every window)", cxxopts::value(frame))
      ("format", "json (one window, with its past and true future), csv (predictions: "
                 "scene,obs_frame,agent,sample,frame,x,y) or ndjson (TrajNet++'s predictions: for one data file, name "
                 "--out after it, e.g. crowds_zara01.ndjson; for a folder, --out is a folder of one STEM.ndjson per "
                 "data file)", cxxopts::value(format)->default_value("json"))
      ("k", "samples", cxxopts::value(k)->default_value("20"))
      ("seed", "sampling seed", cxxopts::value(seed)->default_value("1"))
      ("out", "write JSON to FILE instead of stdout", cxxopts::value(out))
      ("h,help", "show this help");
  AddSampleSpreadFlag(opts);
  AddSingleForecastFlag(opts);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope sample --model assets/models/zara1-v1.pt --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt --frame 800 --k 20",
                     "modescope sample --model assets/models/zara1-v1.pt --data assets/data/eth_ucy/zara1/test --format csv --out zara1-test.csv",
                     "modescope sample --model assets/models/zara1-v1.pt --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt --format ndjson --out crowds_zara01.ndjson"}))
    return 0;
  CheckUser(!model_path.empty(), "sample: --model FILE is required");
  SampleRequest request{data, std::nullopt, format, k, seed, SingleForecastOf(args), out};
  if (args.count("frame")) request.frame = frame;
  request.Check();  // before the model loads: a wrong option is one line at once
  SetComputeThreads(1);
  Predictor model = Predictor::Load(model_path);
  ApplySampleSpreadFlag(args, model);
  WriteSamples(model, request);
  return 0;
}

}  // namespace modescope
