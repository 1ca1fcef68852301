#pragma once
// Timing kernels for `modescope bench`: they measure, they assert nothing.
#include <string>
#include <vector>

#include "model/model_options.h"
#include "model/window.h"

namespace modescope {

// Training throughput: runs `repeats` passes of forward, backward and an
// RMSprop step over `windows` in batches, returning windows per second of each pass.
// With `trace_path`, one more pass runs under LibTorch's autograd profiler and
// writes a Chrome trace (chrome://tracing) of every operator there.
std::vector<double> TimeTrainingPasses(const ModelOptions& options, const std::vector<Window>& windows, int batch,
                                       int repeats, uint64_t seed, const std::string& trace_path = "");

}  // namespace modescope
