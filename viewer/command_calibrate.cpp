// `calibrate` (the sigma calibration, model/sigma_calibration.h): the spread of sampled futures chosen
// on a val split. Not the camera calibration, which is `calibrate-scene` (command_calibrate_scene.cpp).
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "base/user_error.h"
#include "model/compute_threads.h"
#include "model/sigma_calibration.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {
namespace {

std::vector<double> ParseScales(const std::string& text) {
  std::vector<double> scales;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    CheckUser(used == item.size() && used > 0 && v > 0,
              "--scales: expected positive numbers separated by commas, got \"" + item + "\"");
    scales.push_back(v);
  }
  CheckUser(!scales.empty(), "--scales: expected at least one scale");
  return scales;
}

// The trials and the chosen scale as `calibrate --json` prints them.
std::string TrialsJson(const std::vector<SpreadTrial>& trials, const SpreadTrial& best, const std::string& model_path,
                       const std::string& set, int k, uint64_t seed, size_t windows, const std::string& out) {
  nlohmann::json rows = nlohmann::json::array();
  for (const SpreadTrial& t : trials) {
    const Metrics& m = t.metrics;
    rows.push_back({{"sigma_scale", t.sigma_scale}, {"ade_per_pedestrian", m.ade_ped}, {"fde_per_pedestrian", m.fde_ped},
                    {"ade_joint", m.ade_joint}, {"fde_joint", m.fde_joint}});
  }
  nlohmann::json j = {{"model", model_path}, {"set", set}, {"split", "val"}, {"k", k}, {"seed", seed},
                      {"windows", windows}, {"trials", rows}, {"chosen_sigma_scale", best.sigma_scale}};
  if (!out.empty()) j["out"] = out;
  return j.dump(2);
}

void PrintTrials(const std::vector<SpreadTrial>& trials, const SpreadTrial& best, const std::string& set, int k,
                 size_t windows) {
  std::printf("%-6s val, %zu windows, K = %d\n%8s   %s   %s\n", set.c_str(), windows, k, "scale", "ADE/FDE per-ped",
              "ADE/FDE joint");
  for (const SpreadTrial& t : trials) {
    const Metrics& m = t.metrics;
    std::printf("%8.3g   %.3f / %.3f     %.3f / %.3f%s\n", t.sigma_scale, m.ade_ped, m.fde_ped, m.ade_joint,
                m.fde_joint, &t == &best ? "   *chosen" : "");
  }
}

}  // namespace

int RunCalibrate(int argc, char** argv) {
  cxxopts::Options opts("modescope calibrate",
                        "Choose the spread of sampled futures on a set's val split: each drawn offset's sigma is "
                        "multiplied by a scale, and the scale with the best best-of-K per-pedestrian ADE is kept.");
  std::string model_path, set, out, scales_text, data_root = AssetsDir() + "/data/eth_ucy", val_dir;
  int k = 20;
  uint64_t seed = 1;
  long max_windows = 0;
  opts.add_options()
      ("model", "checkpoint to calibrate", cxxopts::value(model_path))
      ("set", "eth, hotel, univ, zara1 or zara2: its val split is used, never test", cxxopts::value(set)->default_value("zara1"))
      ("scales", "sigma scales to try, comma-separated", cxxopts::value(scales_text)->default_value("1,0.7,0.5,0.35,0.25,0.18"))
      ("k", "samples per window", cxxopts::value(k)->default_value("20"))
      ("seed", "sampling seed", cxxopts::value(seed)->default_value("1"))
      ("max-windows", "use only the first N val windows (0: all)", cxxopts::value(max_windows)->default_value("0"))
      ("data-root", "folder holding the sets", cxxopts::value(data_root))
      ("val", "instead of --set: a folder (or file) of validation scenes, any layout", cxxopts::value(val_dir))
      ("out", "write the checkpoint with the chosen scale to FILE", cxxopts::value(out))
      ("json", "print JSON")
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope calibrate --model runs/zara1-v1/best.pt --set zara1 --out zara1-v1.pt"}))
    return 0;
  CheckUser(!model_path.empty(), "--model: a checkpoint FILE is required");
  CheckUser(k >= 1, "--k: expected at least 1");
  CheckUser(val_dir.empty() || args.count("set") == 0, "--set and --val: give one (a shipped set's val split or your own)");
  if (!val_dir.empty()) set = val_dir;
  const std::vector<double> scales = ParseScales(scales_text);
  SetComputeThreads(1);
  Predictor model = Predictor::Load(model_path);
  std::vector<Window> windows = BuildFolderWindows(val_dir.empty() ? data_root + "/" + set + "/val" : val_dir, model.Options().window);
  if (max_windows > 0 && static_cast<long>(windows.size()) > max_windows) windows.resize(max_windows);
  size_t done = 0;
  const std::vector<SpreadTrial> trials = TrySigmaScales(model, windows, scales, k, seed, [&](const SpreadTrial& t) {
    std::fprintf(stderr, "calibrate: scale %g (%zu of %zu): val ADE %.3f FDE %.3f\n", t.sigma_scale, ++done,
                 scales.size(), t.metrics.ade_ped, t.metrics.fde_ped);
  });
  const SpreadTrial& best = BestTrial(trials);
  model.SetSampleSigmaScale(best.sigma_scale);
  if (!out.empty()) model.Save(out);

  if (args.count("json")) {
    std::cout << TrialsJson(trials, best, model_path, set, k, seed, windows.size(), out) << "\n";
    return 0;
  }
  PrintTrials(trials, best, set, k, windows.size());
  if (!out.empty()) std::printf("wrote %s (sample_sigma_scale %g)\n", out.c_str(), best.sigma_scale);
  return 0;
}

}  // namespace modescope
