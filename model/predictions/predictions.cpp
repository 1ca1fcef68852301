// Matching read predictions to the data's windows (predictions.h).
#include "model/predictions/predictions.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "base/read_file.h"
#include "base/user_error.h"
#include "model/formats/fields.h"

namespace modescope {

void AddPrediction(Predictions& p, const PredictionRow& r, int line, const std::string& where) {
  CheckUser(!r.scene.empty(), where + "empty scene");
  CheckUser(r.obs_frame >= 0 && r.agent >= 0 && r.sample >= 0 && r.frame >= 0,
            where + "negative obs_frame, agent, sample or frame");
  CheckUser(std::isfinite(r.x) && std::isfinite(r.y), where + "x and y must be finite numbers (NaN or infinity given)");
  CheckUser(r.frame > r.obs_frame, where + "predicted frame " + std::to_string(r.frame) + " is not after obs_frame " +
                                       std::to_string(r.obs_frame));
  WindowPredictions::Agent& a = p.windows[{r.scene, r.obs_frame}].agents[r.agent];
  if (a.at.empty()) a.line = line;
  CheckUser(a.at.emplace(std::make_pair(r.sample, r.frame), std::make_pair(static_cast<float>(r.x), static_cast<float>(r.y)))
                .second,
            where + "duplicate row: scene " + formats::Shorten(r.scene) + ", obs_frame " + std::to_string(r.obs_frame) +
                ", agent " + std::to_string(r.agent) + ", sample " + std::to_string(r.sample) + ", frame " +
                std::to_string(r.frame));
}

void FinishPredictions(Predictions& p) {
  CheckUser(!p.windows.empty(), p.path + ": no predictions");
  // Every agent has samples 0..K-1, the same K everywhere.
  p.k = 0;
  for (const auto& [key, w] : p.windows)
    for (const auto& [agent, a] : w.agents) {
      std::set<int> samples;
      for (const auto& [sf, xy] : a.at) samples.insert(sf.first);
      const int k = *samples.rbegin() + 1;
      const std::string where = formats::Where(p.path, a.line) + "scene " + formats::Shorten(key.first) + ", obs_frame " +
                                std::to_string(key.second) + ", agent " + std::to_string(agent) + ": ";
      CheckUser(static_cast<int>(samples.size()) == k,
                where + "samples 0.." + std::to_string(k - 1) + " expected, " + std::to_string(samples.size()) + " given");
      if (p.k == 0) p.k = k;
      CheckUser(k == p.k, where + std::to_string(k) + " samples, but " + std::to_string(p.k) +
                              " for the agents before it (mixed K)");
    }
}

const std::string& FileOf(const Predictions& p, const WindowPredictions& w) { return w.file.empty() ? p.path : w.file; }

Predictions ReadPredictions(const std::string& path) {
  if (!std::filesystem::is_directory(path)) {
    if (std::filesystem::path(path).extension() == ".ndjson")
      return ParsePredictionsNdjson(ReadTextFile(path, "the predictions file"), path);
    return ReadPredictionsCsv(path);
  }
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(path))
    if (e.is_regular_file() && e.path().extension() == ".ndjson") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  CheckUser(!files.empty(), path + ": a folder of predictions holds TrajNet++ .ndjson files (one per data file); none here");
  Predictions all;
  all.path = path;
  all.by_stem = true;
  for (const std::string& file : files) {
    Predictions one = ParsePredictionsNdjson(ReadTextFile(file, "the predictions file"), file);
    CheckUser(all.k == 0 || one.k == all.k, file + ": " + std::to_string(one.k) + " samples per agent, but " + files[0] +
                                                " has " + std::to_string(all.k));
    all.k = one.k;
    for (auto& [key, w] : one.windows) {
      w.file = file;
      all.windows.emplace(key, std::move(w));  // keys differ: each file's scene is its own stem
    }
  }
  return all;
}

namespace {

// The key of `w`'s predictions: its scene's name (or stem) and its last observed frame.
std::pair<std::string, int> KeyOf(const Predictions& p, const Window& w, int obs_steps) {
  const std::string scene = p.by_stem ? std::filesystem::path(w.scene).stem().string() : w.scene;
  return {scene, w.FrameOfStep(obs_steps - 1)};
}

}  // namespace

std::optional<Futures> PredictionsOfWindow(const Predictions& p, const Window& w, int obs_steps, int pred_steps,
                                           bool sample_mean) {
  const int obs_frame = w.FrameOfStep(obs_steps - 1);
  const auto it = p.windows.find(KeyOf(p, w, obs_steps));
  if (it == p.windows.end()) return std::nullopt;
  const WindowPredictions& wp = it->second;
  Futures f;
  f.k = p.k;
  f.agents = w.NumAgents();
  f.pred_steps = pred_steps;
  f.pos_m.assign(static_cast<size_t>(f.k) * f.agents * pred_steps * 2, 0.f);
  for (int a = 0; a < f.agents; ++a) {
    const auto ai = wp.agents.find(w.ped_ids[a]);
    CheckUser(ai != wp.agents.end(), FileOf(p, wp) + ": the window of " + w.scene + " ending at frame " +
                                         std::to_string(obs_frame) + " has no predictions for pedestrian " +
                                         std::to_string(w.ped_ids[a]));
    const WindowPredictions::Agent& ag = ai->second;
    const std::string where = formats::Where(FileOf(p, wp), ag.line) + "pedestrian " + std::to_string(w.ped_ids[a]) + ": ";
    CheckUser(static_cast<int>(ag.at.size()) == f.k * pred_steps,
              where + std::to_string(ag.at.size()) + " rows, expected " + std::to_string(f.k) + " samples x " +
                  std::to_string(pred_steps) + " frames (the data's horizon)");
    for (int s = 0; s < f.k; ++s)
      for (int t = 0; t < pred_steps; ++t) {
        const int frame = w.FrameOfStep(obs_steps + t);
        const auto at = ag.at.find({s, frame});
        CheckUser(at != ag.at.end(), where + "sample " + std::to_string(s) + " has no frame " + std::to_string(frame) +
                                         " (the predicted frames are " + std::to_string(w.FrameOfStep(obs_steps)) +
                                         ".." + std::to_string(w.FrameOfStep(obs_steps + pred_steps - 1)) + ")");
        const size_t i = ((static_cast<size_t>(s) * f.agents + a) * pred_steps + t) * 2;
        f.pos_m[i] = at->second.first;
        f.pos_m[i + 1] = at->second.second;
      }
  }
  // The agents predicted for this window must be its agents.
  for (const auto& [ped, ag] : wp.agents) {
    bool known = false;
    for (int id : w.ped_ids) known = known || id == ped;
    CheckUser(known, formats::Where(FileOf(p, wp), ag.line) + "pedestrian " + std::to_string(ped) +
                         " is not in the data's window of " + w.scene + " ending at frame " + std::to_string(obs_frame));
  }
  f.most_likely_m = sample_mean ? SingleForecastFromSamples(f, SingleForecast::kSampleMean)
                                : std::vector<float>(f.pos_m.begin(), f.pos_m.begin() + f.agents * pred_steps * 2);
  return f;
}

MatchedPredictions MatchPredictions(const Predictions& p, const std::vector<Window>& windows, int obs_steps,
                                    int pred_steps, bool partial, bool sample_mean) {
  MatchedPredictions m;
  std::set<std::pair<std::string, int>> used;
  for (const Window& w : windows) {
    const int obs_frame = w.FrameOfStep(obs_steps - 1);
    std::optional<Futures> f = PredictionsOfWindow(p, w, obs_steps, pred_steps, sample_mean);
    if (!f) {
      CheckUser(partial, p.path + ": no predictions for the window of " + w.scene + " ending its observation at frame " +
                             std::to_string(obs_frame) + " (--partial leaves such windows out)");
      ++m.left_out;
      continue;
    }
    used.insert(KeyOf(p, w, obs_steps));
    m.windows.push_back(&w);
    m.futures.push_back(std::move(*f));
  }
  for (const auto& [key, wp] : p.windows)
    CheckUser(used.count(key) > 0, formats::Where(FileOf(p, wp), wp.agents.begin()->second.line) + "no window of the data is " +
                                       formats::Shorten(key.first) + " ending its observation at frame " + std::to_string(key.second));
  CheckUser(!m.windows.empty(), p.path + ": no window of the data has predictions");
  return m;
}

}  // namespace modescope
