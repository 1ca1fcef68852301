#include "model/bench.h"

#include <chrono>

#include "model/atomic_file.h"
#include "model/internal/predictor_impl.h"

namespace modescope {

std::vector<double> TimeTrainingPasses(const ModelOptions& options, const std::vector<Window>& windows, int batch,
                                       int repeats, uint64_t seed, const std::string& trace_path) {
  Predictor model(options, seed);
  auto& net = model.impl().net;
  net->train();
  torch::optim::RMSprop optimizer(net->parameters(), torch::optim::RMSpropOptions(1e-3));
  auto gen = internal::MakeGenerator(seed);
  std::vector<internal::Batch> batches;
  for (size_t i = 0; i < windows.size(); i += batch) {
    std::vector<const Window*> chunk;
    for (size_t j = i; j < std::min(windows.size(), i + batch); ++j) chunk.push_back(&windows[j]);
    batches.push_back(internal::MakeBatch(chunk));
  }
  auto pass = [&] {
    for (const auto& b : batches) {
      auto out = net->ForwardTeacher(b, gen);
      auto loss = out.mdn + options.beta * out.social;
      optimizer.zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(net->parameters(), 10.0);
      optimizer.step();
    }
  };
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    pass();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    rates.push_back(windows.size() / s);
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

}  // namespace modescope
