#pragma once
// The model's hyperparameters as command-line options, shared by the commands
// that build a model (train, bench).
#include <cxxopts.hpp>
#include <string>

#include "model/model_options.h"

namespace modescope {

void AddModelFlags(cxxopts::Options& opts, const ModelOptions& defaults);
void ApplyModelFlags(const cxxopts::ParseResult& args, ModelOptions& o);

// "1h 02m", "3m 10s", "12s".
std::string FormatDuration(double seconds);

}  // namespace modescope
