// The predictions CSV (predictions.h): scene,obs_frame,agent,sample,frame,x,y.
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "base/read_file.h"
#include "base/user_error.h"
#include "model/formats/fields.h"
#include "model/predictions/predictions.h"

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
    const auto f = formats::SplitCommas(s);
    CheckUser(f.size() == 7, where + "expected 7 columns (" + kHeader + "), got " + std::to_string(f.size()));
    CheckUser(!f[0].empty(), where + "empty scene");
    const int obs_frame = static_cast<int>(formats::ParseId(f[1], "obs_frame", "a frame id", where));
    const int agent = static_cast<int>(formats::ParseId(f[2], "agent", "a pedestrian id", where));
    const int sample = static_cast<int>(formats::ParseId(f[3], "sample", "a sample index", where));
    const int frame = static_cast<int>(formats::ParseId(f[4], "frame", "a frame id", where));
    const double x = formats::ParseNumber(f[5], "x", where), y = formats::ParseNumber(f[6], "y", where);
    CheckUser(frame > obs_frame, where + "predicted frame " + std::to_string(frame) + " is not after obs_frame " +
                                     std::to_string(obs_frame));
    WindowPredictions::Agent& a = p.windows[{std::string(f[0]), obs_frame}].agents[agent];
    if (a.at.empty()) a.line = line;
    CheckUser(a.at.emplace(std::make_pair(sample, frame), std::make_pair(static_cast<float>(x), static_cast<float>(y))).second,
              where + "duplicate row: scene " + formats::Shorten(f[0]) + ", obs_frame " + std::to_string(obs_frame) +
                  ", agent " + std::to_string(agent) + ", sample " + std::to_string(sample) + ", frame " +
                  std::to_string(frame));
  });
  CheckUser(header, path + ": empty (expected the header \"" + kHeader + "\")");
  CheckUser(!p.windows.empty(), path + ": no predictions after the header");
  // Every agent has samples 0..K-1, the same K everywhere.
  for (const auto& [key, w] : p.windows)
    for (const auto& [agent, a] : w.agents) {
      std::set<int> samples;
      for (const auto& [sf, xy] : a.at) samples.insert(sf.first);
      const int k = *samples.rbegin() + 1;
      const std::string where = formats::Where(path, a.line) + "scene " + formats::Shorten(key.first) + ", obs_frame " +
                                std::to_string(key.second) + ", agent " + std::to_string(agent) + ": ";
      CheckUser(static_cast<int>(samples.size()) == k,
                where + "samples 0.." + std::to_string(k - 1) + " expected, " + std::to_string(samples.size()) + " given");
      if (p.k == 0) p.k = k;
      CheckUser(k == p.k, where + std::to_string(k) + " samples, but " + std::to_string(p.k) +
                              " for the agents before it (mixed K)");
    }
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
