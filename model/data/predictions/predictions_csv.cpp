// The predictions CSV (predictions.h): scene,obs_frame,agent,sample,frame,x,y.
#include <cstdio>
#include <sstream>

#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/formats/fields.h"
#include "model/data/predictions/predictions.h"

namespace modescope {

namespace {

const char* const kHeader = "scene,obs_frame,agent,sample,frame,x,y";

}  // namespace

Predictions ReadPredictionsCsv(const std::string& path) {
  return ParsePredictionsCsv(ReadTextFile(path, "the predictions file"), path);
}

Predictions ParsePredictionsCsv(const std::string& text, const std::string& path) {
  Predictions p;
  p.path = path;
  bool header = false;
  formats::ForEachLine(text, [&](int line, std::string_view s) {
    const std::string where = formats::Where(path, line);
    formats::CheckText(s, where, "a predictions CSV");
    if (s.empty()) return;
    if (!header) {
      CheckUser(s == kHeader, where + "expected the header \"" + kHeader + "\", got \"" + formats::Shorten(s) + "\"");
      header = true;
      return;
    }
    const auto f = SplitCsvCells(s);
    CheckUser(f.size() == 7, where + "expected 7 columns (" + kHeader + "), got " + std::to_string(f.size()));
    CheckUser(!f[0].empty(), where + "empty scene");
    PredictionRow r;
    r.scene = std::string(f[0]);
    r.obs_frame = static_cast<int>(formats::ParseId(f[1], "obs_frame", "a frame id", where));
    r.agent = static_cast<int>(formats::ParseId(f[2], "agent", "a pedestrian id", where));
    r.sample = static_cast<int>(formats::ParseId(f[3], "sample", "a sample index", where));
    r.frame = static_cast<int>(formats::ParseId(f[4], "frame", "a frame id", where));
    r.x = formats::ParseNumber(f[5], "x", where);
    r.y = formats::ParseNumber(f[6], "y", where);
    AddPrediction(p, r, line, where);
  });
  CheckUser(header, path + ": empty (expected the header \"" + kHeader + "\")");
  FinishPredictions(p);
  return p;
}

std::string FormatPredictionsCsv(const std::vector<const Window*>& windows, const std::vector<Futures>& futures,
                                 int obs_steps) {
  std::ostringstream o;
  o << kHeader << "\n";
  char buf[160];
  for (size_t w = 0; w < windows.size(); ++w) {
    const Window& win = *windows[w];
    const Futures& f = futures[w];
    const int obs_frame = win.FrameOfStep(obs_steps - 1);
    for (int a = 0; a < f.agents; ++a)
      for (int s = 0; s < f.k; ++s)
        for (int t = 0; t < f.pred_steps; ++t) {
          // %.9g: a float's every bit, so that reading it back gives the same numbers.
          std::snprintf(buf, sizeof buf, "%s,%d,%d,%d,%d,%.9g,%.9g\n", win.scene.c_str(), obs_frame, win.ped_ids[a], s,
                        win.FrameOfStep(obs_steps + t), f.At(s, a, t, 0), f.At(s, a, t, 1));
          o << buf;
        }
  }
  return o.str();
}

}  // namespace modescope
