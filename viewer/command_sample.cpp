#include <cxxopts.hpp>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/user_error.h"
#include "model/evaluate.h"
#include "model/predictions/predictions.h"
#include "model/predictor.h"
#include "model/scene.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/model_flags.h"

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
  CheckUser(!data.empty(), "sample: --data FILE is required");
  CheckUser(format == "json" || format == "csv" || format == "ndjson",
            "--format: expected json, csv or ndjson, got \"" + format + "\"");
  CheckUser(args.count("frame") > 0 || format != "json",
            "sample: --frame F is required (or --format csv or ndjson: every window)");
  // TrajNet++ keeps one predictions file per data file, named after it: a folder's go into a folder.
  const bool ndjson_folder = format == "ndjson" && std::filesystem::is_directory(data);
  CheckUser(!ndjson_folder || !out.empty(), "--format ndjson of a folder: --out FOLDER is required (one STEM.ndjson "
                                            "per data file, as TrajNet++ lays them out)");
  CheckUser(!ndjson_folder || args.count("frame") == 0, "--frame: a window of one data file; give --data FILE");
  SetComputeThreads(1);
  Predictor model = Predictor::Load(model_path);
  ApplySampleSpreadFlag(args, model);
  const SingleForecast single = SingleForecastOf(args);
  if (format != "json") {
    // Every window (eval's windows and draws), or the one ending at --frame.
    std::vector<Window> windows;
    if (args.count("frame")) {
      WindowOptions one = model.Options().window;
      one.min_agents = 1;
      windows.push_back(WindowEndingObservationAt(LoadScene(data), frame, one));
    } else {
      windows = BuildFolderWindows(data, model.Options().window);
    }
    CheckUser(!windows.empty(), data + ": no windows");
    const std::vector<Futures> futures = SampleWindows(model, windows, k, seed, 64, single);
    std::vector<const Window*> ptrs;
    for (const Window& w : windows) ptrs.push_back(&w);
    const int obs = model.Options().window.obs_steps;
    // The windows were read with the default scene options: their step is ndjson's 1 / fps.
    const double step_s = SceneOptions{}.step_s;
    if (ndjson_folder) {
      // Each data file's windows (they come grouped by file, in ListSceneFiles' order) to its own file.
      OutputFolder folder(out);
      std::set<std::string> stems;
      for (const std::string& file : ListSceneFiles(data)) {
        const std::string name = std::filesystem::path(file).filename().string();
        CheckUser(stems.insert(std::filesystem::path(file).stem().string()).second,
                  file + ": another data file of " + data + " has the same name; TrajNet++ names predictions by it");
        std::vector<const Window*> here;
        std::vector<Futures> theirs;
        for (size_t w = 0; w < windows.size(); ++w)
          if (windows[w].scene == name) here.push_back(&windows[w]), theirs.push_back(futures[w]);
        if (here.empty()) continue;  // too short for a window: no predictions to write
        const std::string stem = std::filesystem::path(file).stem().string();
        WriteFileAtomically(folder.File(stem + ".ndjson"),
                            FormatPredictionsNdjson(here, theirs, obs, step_s));
      }
      folder.Commit();
      return 0;
    }
    const std::string csv = format == "csv" ? FormatPredictionsCsv(ptrs, futures, obs)
                                            : FormatPredictionsNdjson(ptrs, futures, obs, step_s);
    if (out.empty()) std::cout << csv;
    else WriteFileAtomically(out, csv);
    return 0;
  }
  const Scene scene = LoadScene(data);
  WindowOptions w = model.Options().window;
  w.min_agents = 1;
  const Window window = WindowEndingObservationAt(scene, frame, w);
  const Futures f = model.Sample({&window}, k, seed, {}, single)[0];
  nlohmann::json agents = nlohmann::json::array();
  for (int a = 0; a < f.agents; ++a) {
    nlohmann::json past = nlohmann::json::array(), truth = nlohmann::json::array(), ml = nlohmann::json::array();
    for (int t = 0; t < window.num_steps; ++t) {
      (t < w.obs_steps ? past : truth).push_back({window.Pos(a, t, 0), window.Pos(a, t, 1)});
    }
    nlohmann::json samples = nlohmann::json::array();
    for (int s = 0; s < f.k; ++s) {
      nlohmann::json path = nlohmann::json::array();
      for (int t = 0; t < f.pred_steps; ++t) path.push_back({f.At(s, a, t, 0), f.At(s, a, t, 1)});
      samples.push_back(path);
    }
    for (int t = 0; t < f.pred_steps; ++t) ml.push_back({f.MostLikely(a, t, 0), f.MostLikely(a, t, 1)});
    agents.push_back({{"ped", window.ped_ids[a]}, {"past", past}, {"future_truth", truth}, {"most_likely", ml},
                      {"samples", samples}});
  }
  nlohmann::json j = {{"data", data},     {"frame", frame},   {"first_frame", window.start_frame},
                      {"k", k},           {"seed", seed},     {"obs_steps", w.obs_steps}, {"single", Name(single)},
                      {"pred_steps", w.pred_steps}, {"step_s", scene.options.step_s}, {"agents", agents}};
  if (out.empty()) std::cout << j.dump() << "\n";
  else WriteFileAtomically(out, j.dump() + "\n");
  return 0;
}

}  // namespace modescope
