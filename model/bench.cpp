#include "model/bench.h"

#include <chrono>

#include "base/atomic_file.h"
#include "model/edge_effects.h"
#include "model/distributed/ranks.h"
#include "model/internal/predictor_impl.h"
#include "model/internal/train_step.h"

namespace modescope {

std::vector<double> TimeTrainingPasses(const ModelOptions& options, const std::vector<Window>& windows, int batch,
                                       int repeats, uint64_t seed, const std::string& trace_path,
                                       const RankOptions* rank_options, int warmup, RankTiming* timing) {
  Predictor model(options, seed);
  auto& net = ImplOf(model).net;
  net->train();
  torch::optim::RMSprop optimizer(net->parameters(), torch::optim::RMSpropOptions(1e-3));
  std::unique_ptr<Ranks> ranks;
  if (rank_options && rank_options->Distributed()) ranks = std::make_unique<Ranks>(*rank_options);
  std::vector<std::vector<const Window*>> batches;
  std::vector<internal::BatchDraws> draws;
  for (size_t i = 0; i < windows.size(); i += batch) {
    batches.emplace_back();
    draws.emplace_back();
    for (size_t j = i; j < std::min(windows.size(), i + batch); ++j) {
      batches.back().push_back(&windows[j]);
      draws.back().noise_seed.push_back(seed * 1000003ull + j);
    }
  }
  auto pass = [&] {
    for (size_t i = 0; i < batches.size(); ++i)
      internal::TrainStep(net, optimizer, batches[i], draws[i], {options.beta, options.anchor, 0.0}, 10.0, ranks.get(),
                          false);
  };
  for (int w = 0; w < warmup; ++w) pass();
  if (ranks) ranks->ResetTiming();
  std::vector<double> rates;
  double pass_s = 0;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    pass();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(windows.size() / s);
    pass_s += s;
  }
  if (timing && ranks) {
    *timing = ranks->timing();
    timing->pass_s = pass_s;
    timing->steps = static_cast<long>(batches.size()) * repeats;
  }
  if (!trace_path.empty()) {
    const std::string tmp = TemporaryPathFor(trace_path);
    {
      torch::autograd::profiler::RecordProfile profile(tmp);
      pass();
    }
    CommitTemporary(tmp, trace_path);
  }
  return rates;
}

namespace {

double SecondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<const Window*> PointersTo(const std::vector<Window>& windows) {
  std::vector<const Window*> ptrs;
  for (const Window& w : windows) ptrs.push_back(&w);
  return ptrs;
}

}  // namespace

std::vector<double> TimeSamplingPasses(const Predictor& model, const std::vector<Window>& windows, int k, int repeats) {
  const std::vector<const Window*> ptrs = PointersTo(windows);
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < ptrs.size(); i += 64) {
      std::vector<const Window*> chunk(ptrs.begin() + i, ptrs.begin() + std::min(ptrs.size(), i + 64));
      model.Sample(chunk, k, r);
    }
    rates.push_back(windows.size() / SecondsSince(t0));
  }
  return rates;
}

std::vector<double> TimeEdgeEffects(const Predictor& model, const std::vector<Window>& windows, int repeats, long& edges) {
  const std::vector<const Window*> ptrs = PointersTo(windows);
  std::vector<double> seconds;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto effects = EdgeEffects(model, ptrs);
    seconds.push_back(SecondsSince(t0));
    edges = 0;
    for (const auto& e : effects) edges += static_cast<long>(e.size());
  }
  return seconds;
}

}  // namespace modescope
