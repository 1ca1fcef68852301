// Matching read predictions to the data's windows (predictions.h).
#include "model/data/predictions/predictions.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/formats/fields.h"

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
  // Every agent has samples 0..K-1, the same K everywhere: K is the file's most common count of
  // samples (so an agent short of one is the one named, whichever comes first).
  std::map<int, long> agents_with;  // sample count -> agents
  for (const auto& [key, w] : p.windows)
    for (const auto& [agent, a] : w.agents) {
      std::set<int> samples;
      for (const auto& [sf, xy] : a.at) samples.insert(sf.first);
      ++agents_with[static_cast<int>(samples.size())];
    }
  p.k = 0;
  long most = 0;
  for (const auto& [k, n] : agents_with)
    if (n > most) p.k = k, most = n;
  auto samples_text = [](int n) { return std::to_string(n) + (n == 1 ? " sample" : " samples"); };
  for (const auto& [key, w] : p.windows)
    for (const auto& [agent, a] : w.agents) {
      std::set<int> samples;
      for (const auto& [sf, xy] : a.at) samples.insert(sf.first);
      const std::string where = formats::Where(p.path, a.line) + "scene " + formats::Shorten(key.first) + ", obs_frame " +
                                std::to_string(key.second) + ", agent " + std::to_string(agent) + ": ";
      std::string missing, extra;
      for (int s = 0; s < p.k; ++s)
        if (!samples.count(s)) missing += (missing.empty() ? "" : ", ") + std::to_string(s);
      for (int s : samples)
        if (s >= p.k) extra += (extra.empty() ? "" : ", ") + std::to_string(s);
      CheckUser(missing.empty() && extra.empty(),
                where + "has " + samples_text(static_cast<int>(samples.size())) + ", but most agents of the file have " +
                    samples_text(p.k) + " (0.." + std::to_string(p.k - 1) + "):" +
                    (missing.empty() ? "" : " missing sample " + missing + (extra.empty() ? "" : ";")) +
                    (extra.empty() ? "" : " sample " + extra + " beyond them"));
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
        if (at == ag.at.end()) {
          // Say which frames the file has, and what obs_frame means: an obs_frame one step off reads as
          // "no frame F" for a frame the file may well hold under another window.
          int lo = -1, hi = -1;
          for (const auto& [sf, xy] : ag.at)
            if (sf.first == s) {
              if (lo < 0 || sf.second < lo) lo = sf.second;
              hi = std::max(hi, sf.second);
            }
          throw UserError(where + "sample " + std::to_string(s) + " has frames " + std::to_string(lo) + ".." +
                          std::to_string(hi) + ", but the data's window ending its observation at obs_frame " +
                          std::to_string(obs_frame) + " predicts frames " + std::to_string(w.FrameOfStep(obs_steps)) +
                          ".." + std::to_string(w.FrameOfStep(obs_steps + pred_steps - 1)) +
                          " (obs_frame is the last observed frame; the first predicted frame is one step after it)");
        }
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
  // Scenes the file and the data share: none at all is a naming slip (the stem for the file name,
  // say), worth naming both for.
  std::set<std::string> data_scenes, file_scenes;
  for (const Window& w : windows) data_scenes.insert(KeyOf(p, w, obs_steps).first);
  for (const auto& [key, wp] : p.windows) file_scenes.insert(key.first);
  bool shared = false;
  for (const std::string& s : file_scenes) shared = shared || data_scenes.count(s) > 0;
  auto list = [](const std::set<std::string>& names) {
    std::string text;
    int n = 0;
    for (const std::string& name : names) {
      if (n++ == 4) return text + ", ...";
      text += (text.empty() ? "" : ", ") + formats::Shorten(name);
    }
    return text;
  };
  CheckUser(shared || windows.empty(), p.path + ": its scene column names " + list(file_scenes) +
                                           ", none of the data's scenes (" + list(data_scenes) +
                                           "): the scene is the data file's name as the data has it");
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
    // Sample 0's first predicted position against the last observed one (x and y swapped, another
    // frame or unit: every start is far).
    for (int a = 0; a < f->agents; ++a) {
      ++m.starts;
      const double dx = f->At(0, a, 0, 0) - w.Pos(a, obs_steps - 1, 0), dy = f->At(0, a, 0, 1) - w.Pos(a, obs_steps - 1, 1);
      m.far_starts += std::sqrt(dx * dx + dy * dy) > kFarStartM;
    }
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
