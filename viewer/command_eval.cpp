#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "model/atomic_file.h"
#include "model/baselines.h"
#include "model/evaluate.h"
#include "model/predictor.h"
#include "model/scene.h"
#include "model/user_error.h"
#include "viewer/commands.h"
#include "viewer/model_flags.h"

namespace modescope {
namespace {

const std::vector<std::string> kSets = {"eth", "hotel", "univ", "zara1", "zara2"};

std::string Replace(std::string text, const std::string& key, const std::string& value) {
  for (size_t p; (p = text.find(key)) != std::string::npos;) text.replace(p, key.size(), value);
  return text;
}

}  // namespace

int RunEval(int argc, char** argv) {
  cxxopts::Options opts("modescope eval", "ADE/FDE of a model (or a baseline) on a set's split, best-of-K in both "
                                          "conventions: per pedestrian and joint per window.");
  std::string model_path, set, split, baseline, data_root = AssetsDir() + "/data/eth_ucy", out, test_dir;
  int k = 20;
  uint64_t seed = 1;
  double heading_sigma = kHeadingSigmaDeg;
  opts.add_options()
      ("model", "checkpoint; with --all, {set} in the name is replaced by each set", cxxopts::value(model_path))
      ("baseline", "cv, kalman or cv-sampled (K headings around constant velocity) instead of a model",
       cxxopts::value(baseline))
      ("heading-sigma", "cv-sampled: the standard deviation of each sample's heading change, degrees",
       cxxopts::value(heading_sigma)->default_value(std::to_string(static_cast<int>(kHeadingSigmaDeg))))
      ("set", "eth, hotel, univ, zara1 or zara2", cxxopts::value(set)->default_value("zara1"))
      ("split", "test, val or train", cxxopts::value(split)->default_value("test"))
      ("all", "the five sets and their average")
      ("test", "instead of --set/--split: a folder (or file) of scenes, any layout", cxxopts::value(test_dir))
      ("k", "samples per window", cxxopts::value(k)->default_value("20"))
      ("seed", "sampling seed", cxxopts::value(seed)->default_value("1"))
      ("data-root", "folder holding the sets", cxxopts::value(data_root))
      ("json", "print JSON")
      ("out", "also write the JSON to FILE", cxxopts::value(out))
      ("h,help", "show this help");
  AddSampleSpreadFlag(opts);
  AddSingleForecastFlag(opts);
  auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << "\nExamples:\n  modescope eval --model assets/models/zara1-v1.pt --set zara1\n"
                 "  modescope eval --baseline kalman --all\n"
                 "  modescope eval --baseline cv-sampled --heading-sigma 25 --k 20 --all\n"
                 "  modescope eval --model assets/models/zara1-v1.pt --set zara1 --single mean\n  modescope eval --model 'runs/{set}-v1/best.pt' --all --json\n"
                 "  modescope eval --model runs/mine/best.pt --test my-data/test\n";
    return 0;
  }
  CheckUser(model_path.empty() != baseline.empty(),
            "eval: give exactly one of --model FILE or --baseline cv|kalman|cv-sampled");
  CheckUser(baseline.empty() || baseline == "cv" || baseline == "kalman" || baseline == "cv-sampled",
            "--baseline: expected cv, kalman or cv-sampled, got \"" + baseline + "\"");
  CheckUser(heading_sigma >= 0, "--heading-sigma: expected a non-negative angle in degrees");
  CheckUser(k >= 1, "--k: expected at least 1 sample, got " + std::to_string(k));
  // "all": every option's K = 1 from the same draws (the K = 1 column is then the default's).
  const bool all_singles = args["single"].as<std::string>() == "all";
  CheckUser(!all_singles || baseline.empty(), "--single all: needs --model");
  const SingleForecast single = all_singles ? kDefaultSingleForecast : SingleForecastOf(args);
  double single_sum[2 * sizeof(kSingleForecasts) / sizeof(kSingleForecasts[0])] = {};
  CheckUser(split == "test" || split == "val" || split == "train", "--split: expected test, val or train, got \"" + split + "\"");
  const bool all = args.count("all") > 0;
  CheckUser(test_dir.empty() || (!all && args.count("set") == 0 && args.count("split") == 0),
            "--test: give it alone, not with --set, --split or --all");
  // What each row measures: a shipped set's split, or the folder given ("-" as its set).
  struct Target {
    std::string set, split, folder, model;
  };
  std::vector<Target> targets;
  if (!test_dir.empty()) targets.push_back({"-", test_dir, test_dir, model_path});
  for (const std::string& s : test_dir.empty() ? (all ? kSets : std::vector<std::string>{set}) : std::vector<std::string>{}) {
    CheckUser(std::find(kSets.begin(), kSets.end(), s) != kSets.end(),
              "--set: expected eth, hotel, univ, zara1 or zara2, got \"" + s + "\"");
    targets.push_back({s, split, data_root + "/" + s + "/" + split, Replace(model_path, "{set}", s)});
  }
  SetComputeThreads(1);
  nlohmann::json rows = nlohmann::json::array();
  double sum[6] = {0, 0, 0, 0, 0, 0};
  const std::string what = baseline.empty() ? model_path : baseline;
  if (!args.count("json")) {
    std::printf("%-6s %-5s %7s %8s %8s   %s   %s   %s\n", "set", "split", "windows", "agents", "K",
                "ADE/FDE per-ped", "ADE/FDE joint", "ADE/FDE K=1");
  }
  for (const Target& t : targets) {
    Metrics m;
    nlohmann::json singles;
    if (baseline.empty()) {
      Predictor model = Predictor::Load(t.model);
      ApplySampleSpreadFlag(args, model);
      const auto windows = BuildFolderWindows(t.folder, model.Options().window);
      if (all_singles) {
        const SingleForecastMetrics sm = EvaluateSingleForecasts(model, windows, k, seed);
        m = sm.best_of_k;
        for (size_t s = 0; s < sm.single.size(); ++s) {
          singles[Name(kSingleForecasts[s])] = {{"ade", sm.single[s].ade}, {"fde", sm.single[s].fde}};
          single_sum[2 * s] += sm.single[s].ade;
          single_sum[2 * s + 1] += sm.single[s].fde;
        }
      } else {
        m = Evaluate(model, windows, k, seed, 64, {}, single);
      }
    } else {
      const WindowOptions w;
      const auto windows = BuildFolderWindows(t.folder, w);
      std::vector<const Window*> ptrs;
      std::vector<Futures> futures;
      for (const Window& win : windows) {
        ptrs.push_back(&win);
        if (baseline != "cv-sampled")
          futures.push_back(baseline == "cv" ? PredictConstantVelocity(win, w.obs_steps, w.pred_steps)
                                             : PredictKalman(win, w.obs_steps, w.pred_steps));
      }
      if (baseline == "cv-sampled")
        futures = PredictSampledConstantVelocity(windows, w.obs_steps, w.pred_steps, k, heading_sigma, seed);
      m = ScoreFutures(ptrs, futures, w.obs_steps);
    }
    const double v[6] = {m.ade_ped, m.fde_ped, m.ade_joint, m.fde_joint, m.ade_k1, m.fde_k1};
    for (int i = 0; i < 6; ++i) sum[i] += v[i];
    rows.push_back({{"set", t.set}, {"split", t.split}, {"windows", m.windows}, {"agents", m.agents}, {"k", m.k},
                    {"ade_per_pedestrian", m.ade_ped}, {"fde_per_pedestrian", m.fde_ped},
                    {"ade_joint", m.ade_joint}, {"fde_joint", m.fde_joint},
                    {"ade_k1", m.ade_k1}, {"fde_k1", m.fde_k1}});
    if (all_singles) rows.back()["single_forecasts"] = singles;
    if (!args.count("json")) {
      std::printf("%-6s %-5s %7ld %8ld %8d   %.3f / %.3f     %.3f / %.3f   %.3f / %.3f\n", t.set.c_str(), t.split.c_str(),
                  m.windows, m.agents, m.k, v[0], v[1], v[2], v[3], v[4], v[5]);
      if (all_singles)
        for (auto it = singles.begin(); it != singles.end(); ++it)
          std::printf("         single %-12s %.3f / %.3f\n", it.key().c_str(), it.value()["ade"].get<double>(),
                      it.value()["fde"].get<double>());
    }
  }
  nlohmann::json j = {{"model", what}, {"seed", seed}, {"sets", rows}};
  if (baseline.empty()) j["single"] = all_singles ? "all" : Name(single);
  if (baseline == "cv-sampled") j["heading_sigma_deg"] = heading_sigma;
  if (all) {
    const double n = static_cast<double>(targets.size());
    if (all_singles) {
      nlohmann::json avg;
      for (size_t s = 0; s < sizeof(kSingleForecasts) / sizeof(kSingleForecasts[0]); ++s)
        avg[Name(kSingleForecasts[s])] = {{"ade", single_sum[2 * s] / n}, {"fde", single_sum[2 * s + 1] / n}};
      j["single_forecasts_average"] = avg;
    }
    j["average"] = {{"ade_per_pedestrian", sum[0] / n}, {"fde_per_pedestrian", sum[1] / n},
                    {"ade_joint", sum[2] / n},          {"fde_joint", sum[3] / n},
                    {"ade_k1", sum[4] / n},             {"fde_k1", sum[5] / n}};
    if (!args.count("json")) {
      std::printf("%-6s %-5s %7s %8s %8s   %.3f / %.3f     %.3f / %.3f   %.3f / %.3f\n", "avg", split.c_str(), "", "",
                  "", sum[0] / n, sum[1] / n, sum[2] / n, sum[3] / n, sum[4] / n, sum[5] / n);
    }
  }
  if (args.count("json")) std::cout << j.dump(2) << "\n";
  if (!out.empty()) WriteFileAtomically(out, j.dump(2) + "\n");
  return 0;
}

}  // namespace modescope
