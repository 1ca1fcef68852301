#pragma once
// What `modescope sample` writes (README, "Predictions files"): one window's sampled futures as JSON
// (its past, its true future, the single forecast and every sample), or predictions files of the
// window ending at a frame or of every window (eval's draws: `eval --predictions` scores them as
// `eval --model` does), one CSV or ndjson file, or TrajNet++'s folder of one STEM.ndjson per data file.
#include <optional>
#include <string>

#include "model/evaluate.h"
#include "model/predictor.h"

namespace modescope {

struct SampleRequest {
  std::string data;         // a trajectory file (a folder: every window of its files)
  std::optional<int> frame; // the last observed frame of the one window (none: every window)
  std::string format = "json";  // json, csv or ndjson
  int k = 20;
  uint64_t seed = 1;
  SingleForecast single = kDefaultSingleForecast;
  std::string out;          // file (a folder for ndjson of a folder); empty: stdout
  void Check() const;       // UserError naming the option at fault
};

// Samples and writes as `request` asks.
void WriteSamples(const Predictor& model, const SampleRequest& request);

}  // namespace modescope
