#pragma once
// Timing kernels for `modescope bench`: they measure, they assert nothing.
#include <string>
#include <vector>

#include "model/distributed/rank_options.h"
#include "model/model_options.h"
#include "model/predictor.h"
#include "model/data/window.h"

namespace modescope {

// Training throughput: runs `warmup` untimed and then `repeats` timed passes of
// training steps (Train's own, internal/train_step.h) over `windows` in batches,
// returning windows per second of each timed pass. With `ranks`, this process is
// one rank of a data-parallel run and the rate is the whole run's. With
// `trace_path`, one more pass runs under LibTorch's autograd profiler and writes a
// Chrome trace (chrome://tracing) of every operator there. With ranks and `timing`, where this
// rank's time went over the timed passes (set RankOptions::timed to split waiting from communication).
std::vector<double> TimeTrainingPasses(const ModelOptions& options, const std::vector<Window>& windows, int batch,
                                       int repeats, uint64_t seed, const std::string& trace_path = "",
                                       const RankOptions* ranks = nullptr, int warmup = 0,
                                       RankTiming* timing = nullptr);

// Sampling throughput: `repeats` passes of K joint futures for every window, in batches of 64
// windows (pass r draws with seed r); windows per second of each pass.
std::vector<double> TimeSamplingPasses(const Predictor& model, const std::vector<Window>& windows, int k, int repeats);

// Seconds of each of `repeats` passes of every edge's counterfactual forecasts (model/edge_effects.h,
// G + 2 rollouts per edge) over `windows`; `edges` is set to their count.
std::vector<double> TimeEdgeEffects(const Predictor& model, const std::vector<Window>& windows, int repeats, long& edges);

}  // namespace modescope
