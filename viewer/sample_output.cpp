#include "viewer/sample_output.h"

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>

#include "base/atomic_file.h"
#include "base/output_folder.h"
#include "base/user_error.h"
#include "model/data/predictions/predictions.h"
#include "model/data/scene.h"

namespace modescope {

namespace {

namespace fs = std::filesystem;

// TrajNet++ keeps one predictions file per data file, named after it: a folder's go into a folder.
bool NdjsonFolder(const SampleRequest& r) { return r.format == "ndjson" && fs::is_directory(r.data); }

void WriteText(const std::string& out, const std::string& text) {
  if (out.empty()) std::cout << text;
  else WriteFileAtomically(out, text);
}

// The window whose observation ends at `frame`, with every agent present throughout (even one alone).
Window WindowAt(const Predictor& model, const Scene& scene, int frame) {
  WindowOptions one = model.Options().window;
  one.min_agents = 1;
  return WindowEndingObservationAt(scene, frame, one);
}

nlohmann::json Points(const Futures& f, int a, int sample) {
  nlohmann::json path = nlohmann::json::array();
  for (int t = 0; t < f.pred_steps; ++t)
    path.push_back(sample < 0 ? nlohmann::json{f.MostLikely(a, t, 0), f.MostLikely(a, t, 1)}
                              : nlohmann::json{f.At(sample, a, t, 0), f.At(sample, a, t, 1)});
  return path;
}

// One window as JSON: per agent its past, true future, single forecast ("most_likely") and samples.
std::string WindowJson(const Predictor& model, const SampleRequest& r) {
  const Scene scene = LoadScene(r.data);
  const Window window = WindowAt(model, scene, *r.frame);
  const WindowOptions& w = model.Options().window;
  const Futures f = model.Sample({&window}, r.k, r.seed, {}, r.single)[0];
  nlohmann::json agents = nlohmann::json::array();
  for (int a = 0; a < f.agents; ++a) {
    nlohmann::json past = nlohmann::json::array(), truth = nlohmann::json::array(), samples = nlohmann::json::array();
    for (int t = 0; t < window.num_steps; ++t) (t < w.obs_steps ? past : truth).push_back({window.Pos(a, t, 0), window.Pos(a, t, 1)});
    for (int s = 0; s < f.k; ++s) samples.push_back(Points(f, a, s));
    agents.push_back({{"ped", window.ped_ids[a]}, {"past", past}, {"future_truth", truth}, {"most_likely", Points(f, a, -1)},
                      {"samples", samples}});
  }
  const nlohmann::json j = {{"data", r.data}, {"frame", *r.frame}, {"first_frame", window.start_frame},
                            {"k", r.k}, {"seed", r.seed}, {"obs_steps", w.obs_steps}, {"single", Name(r.single)},
                            {"pred_steps", w.pred_steps}, {"step_s", scene.options.step_s}, {"agents", agents}};
  return j.dump() + "\n";
}

// Each data file's windows (grouped by file, in ListSceneFiles' order) to its own STEM.ndjson.
void WriteNdjsonFolder(const SampleRequest& r, const std::vector<Window>& windows, const std::vector<Futures>& futures,
                       int obs, double step_s) {
  OutputFolder folder(r.out);
  std::set<std::string> stems;
  for (const std::string& file : ListSceneFiles(r.data)) {
    const std::string name = fs::path(file).filename().string(), stem = fs::path(file).stem().string();
    CheckUser(stems.insert(stem).second,
              file + ": another data file of " + r.data + " has the same name; TrajNet++ names predictions by it");
    std::vector<const Window*> here;
    std::vector<Futures> theirs;
    for (size_t w = 0; w < windows.size(); ++w)
      if (windows[w].scene == name) here.push_back(&windows[w]), theirs.push_back(futures[w]);
    if (here.empty()) continue;  // too short for a window: no predictions to write
    WriteFileAtomically(folder.File(stem + ".ndjson"), FormatPredictionsNdjson(here, theirs, obs, step_s));
  }
  folder.Commit();
}

}  // namespace

void SampleRequest::Check() const {
  CheckUser(!data.empty(), "sample: --data FILE is required");
  CheckUser(format == "json" || format == "csv" || format == "ndjson",
            "--format: expected json, csv or ndjson, got \"" + format + "\"");
  CheckUser(frame.has_value() || format != "json", "sample: --frame F is required (or --format csv or ndjson: every window)");
  const bool folder = NdjsonFolder(*this);
  CheckUser(!folder || !out.empty(), "--format ndjson of a folder: --out FOLDER is required (one STEM.ndjson "
                                     "per data file, as TrajNet++ lays them out)");
  CheckUser(!folder || !frame.has_value(), "--frame: a window of one data file; give --data FILE");
}

void WriteSamples(const Predictor& model, const SampleRequest& r) {
  r.Check();
  if (r.format == "json") return WriteText(r.out, WindowJson(model, r));
  // Every window (eval's windows and draws), or the one ending at --frame.
  std::vector<Window> windows;
  if (r.frame) windows.push_back(WindowAt(model, LoadScene(r.data), *r.frame));
  else windows = BuildFolderWindows(r.data, model.Options().window);
  CheckUser(!windows.empty(), r.data + ": no windows");
  const std::vector<Futures> futures = SampleWindows(model, windows, r.k, r.seed, 64, r.single);
  const int obs = model.Options().window.obs_steps;
  const double step_s = SceneOptions{}.step_s;  // the windows were read with the default scene options: ndjson's 1 / fps
  if (NdjsonFolder(r)) return WriteNdjsonFolder(r, windows, futures, obs, step_s);
  std::vector<const Window*> ptrs;
  for (const Window& w : windows) ptrs.push_back(&w);
  WriteText(r.out, r.format == "csv" ? FormatPredictionsCsv(ptrs, futures, obs)
                                     : FormatPredictionsNdjson(ptrs, futures, obs, step_s));
}

}  // namespace modescope
