#pragma once
// The model's hyperparameters as command-line options, shared by the commands
// that build a model (train, bench), and the sampling spread of those that load one.
#include <cxxopts.hpp>
#include <string>

#include "model/model_options.h"
#include "model/predictor.h"

namespace modescope {

void AddModelFlags(cxxopts::Options& opts, const ModelOptions& defaults);
void ApplyModelFlags(const cxxopts::ParseResult& args, ModelOptions& o);

// --sample-sigma-scale, for the commands that sample a loaded model (eval, sample):
// overrides the checkpoint's spread when given.
void AddSampleSpreadFlag(cxxopts::Options& opts);
void ApplySampleSpreadFlag(const cxxopts::ParseResult& args, Predictor& model);

// --single, for the commands that make one forecast (eval, sample, the views).
void AddSingleForecastFlag(cxxopts::Options& opts);
SingleForecast SingleForecastOf(const cxxopts::ParseResult& args);

// "1h 02m", "3m 10s", "12s".
std::string FormatDuration(double seconds);

}  // namespace modescope
