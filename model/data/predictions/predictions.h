#pragma once
// Any predictor's forecasts (README, "Any predictor's forecasts"): K sampled futures of each agent
// of each window, read from a file another model wrote and matched to the data's windows, so that
// eval scores them exactly as it scores a model. One file per format in this folder.
//
// CSV (predictions_csv.cpp): a header `scene,obs_frame,agent,sample,frame,x,y`, then one row per
// predicted position: `scene` the data file's name (crowds_zara01.txt), `obs_frame` the window's
// last observed frame (it names the window: sliding windows predict the same frame many times),
// `agent` the pedestrian id, `sample` 0..K-1, `frame` the predicted frame, x and y in metres.
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/data/futures.h"
#include "model/data/window.h"

namespace modescope {

// One window's predictions: per pedestrian id, its samples' positions by (sample, frame).
struct WindowPredictions {
  struct Agent {
    std::map<std::pair<int, int>, std::pair<float, float>> at;  // (sample, frame) -> (x, y)
    int line = 0;                                               // its first row, for messages
  };
  std::map<int, Agent> agents;
  std::string file;  // the file it was read from, for a folder of files (empty: Predictions::path)
};

struct Predictions {
  std::string path;
  int k = 0;  // samples per agent, the same for every agent
  // Scenes named by the data file's stem (ndjson: TrajNet++ names a predictions file after its data
  // file), not its whole name.
  bool by_stem = false;
  std::map<std::pair<std::string, int>, WindowPredictions> windows;  // (scene, obs_frame) -> its predictions
};

// Reads a predictions file by its extension: .ndjson as TrajNet++'s (predictions_ndjson.cpp), else CSV;
// or a folder of TrajNet++ .ndjson files, one per data file as TrajNet++ lays out a split's predictions,
// as one set (every file the same K; messages name the file at fault).
Predictions ReadPredictions(const std::string& path);

// The file `w` was read from (a folder's file, or p.path).
const std::string& FileOf(const Predictions& p, const WindowPredictions& w);

// TrajNet++'s predictions ndjson: {"track": {"f", "p", "x", "y", "prediction_number", "scene_id"}}
// records, one per predicted position; the scene is the file's stem, each scene_id's window ends its
// observation one predicted step before its first predicted frame. Errors as the CSV's.
Predictions ParsePredictionsNdjson(const std::string& text, const std::string& path);
// futures[w] of windows[w] in that format: a "scene" record per window (id w, its first agent as
// TrajNet++'s primary pedestrian), then every agent's samples; floats as JSON's shortest exact form.
std::string FormatPredictionsNdjson(const std::vector<const Window*>& windows, const std::vector<Futures>& futures,
                                    int obs_steps, double step_s);

// One predicted position, as every format's reader (and the Python module's arrays) give it.
struct PredictionRow {
  std::string scene;  // the data file's name
  int obs_frame = 0;  // the window's last observed frame
  int agent = 0;      // pedestrian id
  int sample = 0;     // 0..K-1
  int frame = 0;      // the predicted frame
  double x = 0, y = 0;
};

// Adds one row to `p`; `where` names it in messages ("file:line: ") and `line` is kept for later
// ones. Throws UserError for a NaN or infinite position, a frame not after obs_frame, a negative
// id or index, or a duplicate (scene, obs_frame, agent, sample, frame).
void AddPrediction(Predictions& p, const PredictionRow& row, int line, const std::string& where);
// Once every row is in: throws UserError when there is none, or an agent's sample indices are not
// 0..K-1 or its K is not the rest's; sets p.k.
void FinishPredictions(Predictions& p);

// Reads a predictions CSV. Throws UserError naming the file and line for a bad header, a
// non-numeric or NaN value, a duplicate (scene, obs_frame, agent, sample, frame), a sample index
// outside 0..K-1 or missing for an agent, or an agent with another K than the rest.
Predictions ReadPredictionsCsv(const std::string& path);
// The same for text in memory; `path` names it in messages.
Predictions ParsePredictionsCsv(const std::string& text, const std::string& path);

// futures[w] of windows[w] as a predictions CSV, every float's bits kept (%.9g).
std::string FormatPredictionsCsv(const std::vector<const Window*>& windows, const std::vector<Futures>& futures,
                                 int obs_steps);

// The predictions of one window as Futures (single forecast: sample 0, or the samples' mean with
// `sample_mean`); nothing when the file has none for it. An agent the window does not have, one it
// lacks, or predicted frames other than its pred_steps frames is an error naming the file and line.
std::optional<Futures> PredictionsOfWindow(const Predictions& p, const Window& w, int obs_steps, int pred_steps,
                                           bool sample_mean = false);

// The predictions of each window, as Futures (single forecast: sample 0, or the mean of the samples
// with `sample_mean`). A window without predictions is an error naming it unless `partial` (then it
// is left out and counted). An agent or window the data do not have, or predicted frames other than
// the window's pred_steps frames, is an error naming the file and line.
struct MatchedPredictions {
  std::vector<const Window*> windows;
  std::vector<Futures> futures;
  long left_out = 0;  // windows of the data without predictions (partial)
  // Agent-windows, and those whose sample 0 starts more than kFarStartM from the agent's last
  // observed position: a pedestrian walks at most about 1 m in one 0.4 s step, so many far starts
  // mean swapped x and y, another coordinate frame or unit (eval warns).
  long starts = 0, far_starts = 0;
};
constexpr double kFarStartM = 2.0;
MatchedPredictions MatchPredictions(const Predictions& p, const std::vector<Window>& windows, int obs_steps,
                                    int pred_steps, bool partial, bool sample_mean = false);

}  // namespace modescope
