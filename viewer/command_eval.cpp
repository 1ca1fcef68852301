#include <algorithm>
#include <cxxopts.hpp>
#include <filesystem>
#include <iostream>

#include "analysis/accuracy_table.h"
#include "base/atomic_file.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "model/data/baselines.h"  // kHeadingSigmaDeg
#include "model/data/shipped_sets.h"
#include "model/predictor.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/model_flags.h"

namespace modescope {
namespace {

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  for (size_t p; (p = text.find(key)) != std::string::npos;) text.replace(p, key.size(), value);
  return text;
}

// What eval's flags fill in before they become a request.
struct EvalArgs {
  std::string model_path, set, split, baseline, predictions, data_root = AssetsDir() + "/data/eth_ucy", out, test_dir;
  int k = 20;
  uint64_t seed = 1;
  double heading_sigma = kHeadingSigmaDeg;
};

void AddEvalFlags(cxxopts::Options& opts, EvalArgs& e) {
  opts.add_options()
      ("model", "checkpoint; with --all, {set} in the name is replaced by each set (default, without --baseline or "
                "--predictions: the shipped model of each set, models/SET-v1.pt of the assets)", cxxopts::value(e.model_path))
      ("baseline", "cv, kalman or cv-sampled (K headings around constant velocity) instead of a model",
       cxxopts::value(e.baseline))
      ("predictions", "instead of a model: another predictor's forecasts, a predictions CSV or TrajNet++ ndjson (.ndjson) "
                      "(scene,obs_frame,agent,sample,frame,x,y; README), or a folder of .ndjson files (one per data "
                      "file, as TrajNet++ lays out a split), scored on the same windows; K = 1 is sample 0 "
                      "(--single mean: the samples' mean)", cxxopts::value(e.predictions))
      ("partial", "--predictions: leave out (and count) the data's windows without predictions instead of failing")
      ("heading-sigma", "cv-sampled: the standard deviation of each sample's heading change, degrees",
       cxxopts::value(e.heading_sigma)->default_value(std::to_string(static_cast<int>(kHeadingSigmaDeg))))
      ("set", "eth, hotel, univ, zara1 or zara2", cxxopts::value(e.set)->default_value("zara1"))
      ("split", "test, val or train", cxxopts::value(e.split)->default_value("test"))
      ("all", "the five sets and their average")
      ("test", "instead of --set/--split: a folder (or file) of scenes, any layout", cxxopts::value(e.test_dir))
      ("k", "samples per window", cxxopts::value(e.k)->default_value("20"))
      ("seed", "sampling seed", cxxopts::value(e.seed)->default_value("1"))
      ("data-root", "folder holding the sets", cxxopts::value(e.data_root))
      ("alone", "--model: also every forecast with every neighbour left out of every agent's edges (the model's own "
                "counterfactual, on the same draws), and the difference with its 95 % interval over blocks of windows")
      ("collision-radius", "a pedestrian's radius for Col-I and Col-II, metres: two forecasts collide when their centres come "
                           "within twice it (TrajNet++'s person_radius)",
       cxxopts::value<double>()->default_value("0.1"))
      ("json", "print JSON")
      ("out", "also write the JSON to FILE", cxxopts::value(e.out))
      ("h,help", "show this help");
  AddSampleSpreadFlag(opts);
  AddSingleForecastFlag(opts);
}

// The request the flags make, checked (AccuracyRequest::Check, shared with the Python module).
AccuracyRequest EvalRequestOf(EvalArgs e, const cxxopts::ParseResult& args) {
  if (e.model_path.empty() && e.baseline.empty() && e.predictions.empty()) {
    // The shipped models, found from any working directory; with --test, --set's (zara1 by default).
    e.model_path = AssetsDir() + "/models/" + (e.test_dir.empty() ? std::string("{set}") : e.set) + "-v1.pt";
    std::fprintf(stderr, "eval: no --model: the shipped model of the set, %s\n", e.model_path.c_str());
  }
  CheckUser((e.model_path.empty() ? 0 : 1) + (e.baseline.empty() ? 0 : 1) + (e.predictions.empty() ? 0 : 1) == 1,
            "eval: give exactly one of --model FILE, --baseline cv|kalman|cv-sampled or --predictions FILE");
  CheckUser(e.predictions.empty() || std::filesystem::exists(e.predictions),
            "--predictions: no such file or folder " + e.predictions);
  AccuracyRequest r;
  r.label = !e.predictions.empty() ? e.predictions : e.baseline.empty() ? e.model_path : e.baseline;
  r.baseline = e.baseline;
  r.predictions = e.predictions;
  r.partial = args.count("partial") > 0;
  r.heading_sigma_deg = e.heading_sigma;
  r.k = e.k;
  r.seed = e.seed;
  // "all": every option's K = 1 from the same draws (the K = 1 column is then the default's).
  r.all_singles = args["single"].as<std::string>() == "all";
  r.single = r.all_singles ? kDefaultSingleForecast : SingleForecastOf(args);
  CheckUser(e.predictions.empty() || args.count("single") == 0 || r.single == SingleForecast::kSampleMean,
            "--single: with --predictions, K = 1 is sample 0 or mean (of the samples)");
  if (args.count("sample-sigma-scale")) r.sample_sigma_scale = args["sample-sigma-scale"].as<double>();
  r.average = args.count("all") > 0;
  r.alone = args.count("alone") > 0;
  r.collisions.person_radius_m = args["collision-radius"].as<double>();
  CheckUser(e.test_dir.empty() || (!r.average && args.count("set") == 0 && args.count("split") == 0),
            "--test: give it alone, not with --set, --split or --all");
  // What each row measures: a shipped set's split, or the folder given ("-" as its set).
  if (!e.test_dir.empty()) r.targets.push_back({"-", e.test_dir, e.test_dir, e.model_path});
  const std::vector<std::string> sets = r.average ? ShippedSets() : std::vector<std::string>{e.set};
  for (const std::string& s : e.test_dir.empty() ? sets : std::vector<std::string>{})
    r.targets.push_back({s, e.split, e.data_root + "/" + s + "/" + e.split, Replace(e.model_path, "{set}", s)});
  r.Check(OptionStyle{true});
  return r;
}

}  // namespace

int RunEval(int argc, char** argv) {
  cxxopts::Options opts("modescope eval", "ADE/FDE of a model (or a baseline) on a set's split, best-of-K in both "
                                          "conventions (per pedestrian and joint per window) and K = 1, and the collision "
                                          "rates Col-I and Col-II of TrajNet++.");
  EvalArgs e;
  AddEvalFlags(opts, e);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope eval --model assets/models/zara1-v1.pt --set zara1",
                     "modescope eval --baseline kalman --all",
                     "modescope eval --baseline cv-sampled --heading-sigma 25 --k 20 --all",
                     "modescope eval --model assets/models/zara1-v1.pt --set zara1 --single mean",
                     "modescope eval --model 'assets/models/{set}-v1.pt' --all --alone   (how much the neighbours matter)",
                     "modescope eval --model 'runs/{set}-v1/best.pt' --all --json",
                     "modescope eval --model runs/mine/best.pt --test my-data/test",
                     "modescope eval --predictions my-model.csv --set zara1   (another predictor's samples)"}))
    return 0;
  const AccuracyRequest r = EvalRequestOf(e, args);
  SetComputeThreads(1);
  const bool text = !args.count("json");
  if (text) std::cout << TextHeader() << std::flush;
  const AccuracyTable table = EvaluateAccuracy(r, [&](const AccuracyRow& row) {
    if (text) std::cout << ToText(row, r.all_singles) << std::flush;
    if (!r.predictions.empty()) std::cerr << FarStartWarning(row, r.predictions);
  });
  const std::string json = ToJson(table);
  if (text) std::cout << TextAverage(table);
  else std::cout << json;
  if (!e.out.empty()) WriteFileAtomically(e.out, json);
  return 0;
}

}  // namespace modescope
