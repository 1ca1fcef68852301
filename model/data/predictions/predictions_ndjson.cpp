// TrajNet++'s predictions ndjson (predictions.h): one JSON object per line, {"scene": {...}} records
// (skipped: a window is named by its frames) and {"track": {"f", "p", "x", "y", "prediction_number",
// "scene_id"}} records, one per predicted position. Tracks without prediction_number are the
// observation TrajNet++'s tools may write beside the predictions, and are skipped too.
// TrajNet++ names a predictions file after its data file, so the scene is the file's stem
// (crowds_zara01.ndjson predicts crowds_zara01.txt or .ndjson). The window's last observed frame
// is one predicted step before the first predicted frame of its scene_id.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "base/user_error.h"
#include "model/data/formats/fields.h"
#include "model/data/predictions/predictions.h"

namespace modescope {
namespace {

struct TrackRecord {
  PredictionRow row;  // scene and obs_frame set once the scene's frames are known
  long scene_id = 0;
  int line = 0;
};

}  // namespace

Predictions ParsePredictionsNdjson(const std::string& text, const std::string& path) {
  Predictions p;
  p.path = path;
  p.by_stem = true;
  const std::string stem = std::filesystem::path(path).stem().string();
  std::vector<TrackRecord> tracks;
  std::map<long, std::set<int>> frames;  // scene_id -> its predicted frames
  formats::ForEachLine(text, [&](int line, std::string_view s) {
    const std::string where = formats::Where(path, line);
    formats::CheckText(s, where, "a predictions ndjson");
    if (s.find_first_not_of(" \t") == std::string_view::npos) return;
    const nlohmann::json j = formats::ParseNdjsonLine(s, where);
    CheckUser(j.is_object() && (j.contains("scene") || j.contains("track")),
              where + "expected a JSON object with a \"scene\" or \"track\" record");
    if (j.contains("scene")) return;
    const nlohmann::json& t = j["track"];
    CheckUser(t.is_object(), where + "expected a \"track\" object");
    if (!t.contains("prediction_number")) return;  // the observation
    auto integer = [&](const char* key) {
      CheckUser(t.contains(key) && t[key].is_number(), where + "track \"" + key + "\": expected a number");
      const double v = t[key].get<double>();
      CheckUser(v == static_cast<double>(static_cast<long>(v)) && v >= 0 && v <= 2.0e9,
                where + "track \"" + key + "\": expected a non-negative integer");
      return static_cast<long>(v);
    };
    auto real = [&](const char* key) {
      CheckUser(t.contains(key) && t[key].is_number(),
                where + "track \"" + key + "\": expected a number (a prediction has no unknown positions)");
      return t[key].get<double>();
    };
    TrackRecord r;
    r.line = line;
    r.scene_id = integer("scene_id");
    r.row.agent = static_cast<int>(integer("p"));
    r.row.sample = static_cast<int>(integer("prediction_number"));
    r.row.frame = static_cast<int>(integer("f"));
    r.row.x = real("x");
    r.row.y = real("y");
    frames[r.scene_id].insert(r.row.frame);
    tracks.push_back(r);
  });
  CheckUser(!tracks.empty(), path + ": no predicted track records (with \"prediction_number\"), expected TrajNet++ ndjson");
  std::map<long, int> obs_frame;
  for (const auto& [id, f] : frames) {
    CheckUser(f.size() >= 2, path + ": scene_id " + std::to_string(id) +
                                 " predicts one frame; its step, and so its observed window, is unknown");
    const int first = *f.begin(), step = *std::next(f.begin()) - first;
    obs_frame[id] = first - step;
  }
  for (TrackRecord& r : tracks) {
    r.row.scene = stem;
    r.row.obs_frame = obs_frame[r.scene_id];
    AddPrediction(p, r.row, r.line, formats::Where(path, r.line));
  }
  FinishPredictions(p);
  return p;
}

std::string FormatPredictionsNdjson(const std::vector<const Window*>& windows, const std::vector<Futures>& futures,
                                    int obs_steps, double step_s) {
  std::string out;
  for (size_t w = 0; w < windows.size(); ++w) {
    const Window& win = *windows[w];
    const Futures& f = futures[w];
    const int last = win.FrameOfStep(obs_steps + f.pred_steps - 1);
    out += nlohmann::json{{"scene", {{"id", w}, {"p", win.ped_ids[0]}, {"s", win.start_frame}, {"e", last},
                                     {"fps", 1.0 / step_s}, {"tag", nlohmann::json::array({0, {}})}}}}
               .dump() +
           "\n";
    for (int a = 0; a < f.agents; ++a)
      for (int s = 0; s < f.k; ++s)
        for (int t = 0; t < f.pred_steps; ++t)
          out += nlohmann::json{{"track",
                                 {{"f", win.FrameOfStep(obs_steps + t)}, {"p", win.ped_ids[a]}, {"x", f.At(s, a, t, 0)},
                                  {"y", f.At(s, a, t, 1)}, {"prediction_number", s}, {"scene_id", w}}}}
                     .dump() +
                 "\n";
  }
  return out;
}

}  // namespace modescope
