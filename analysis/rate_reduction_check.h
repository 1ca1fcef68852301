#pragma once
// Does the social loss see the partition? Per step, the rate reduction R - R_c of the
// model's own mode partition of the step's edges against P random partitions with the
// same mode counts, in two features (docs/MODES.md, "Does the loss see the partition"):
// - the social term's own Z (each edge's chosen mode's slice for the paper's term, or
//   the shared feature for --social-feature shared), a random partition then taking each
//   edge's slice of its random mode, as the loss would;
// - a feature that does not depend on the mode: the mean of the edge's G slices.
// A loss that rewards grouping alike edges scores the model's partition above random.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/neighborhood.h"
#include "model/predictor.h"
#include "model/data/scene.h"

namespace modescope {

// One step's edges: every mode's slice [E, G * d] and each edge's mode.
struct StepEdgeSlices {
  Eigen::MatrixXf slices;
  std::vector<int> mode;
};

// The step's rate reductions: of the model's partition and the mean of `partitions`
// random ones, in the social term's own feature and in the mode-independent one.
struct StepRateReduction {
  double own_model = 0, own_random = 0;
  double shared_model = 0, shared_random = 0;
};

struct RateCheckOptions {
  int partitions = 10;       // random partitions per step
  uint64_t seed = 1;         // the random partitions and the bootstrap
  int resamples = 1000;      // bootstrap over steps for the ratios' intervals
  double eps2 = 0.5;
  bool own_is_shared = false;  // the model's social term uses the shared feature
  void Check() const;          // throws UserError naming the option
};

// One step (at least two edges); `rng` draws the random partitions (shuffles of the modes).
StepRateReduction RateReductionAtStep(const StepEdgeSlices& step, int modes, const RateCheckOptions& o,
                                      std::mt19937_64& rng);

struct FeatureRatio {
  double model_mean = 0, random_mean = 0;  // means over steps
  double ratio = 0, lo = 0, hi = 0;        // model_mean / random_mean and its 95 % bootstrap interval over steps
};

struct RateCheck {
  std::string own_feature;  // "chosen slice" or "shared (mean of the G slices)"
  int modes = 0;
  long steps = 0, edges = 0;
  RateCheckOptions options;
  FeatureRatio own, shared;
};

// The ratios over steps, from the per-step values.
RateCheck SummariseRateCheck(const std::vector<StepRateReduction>& steps, long edges, int modes,
                             const RateCheckOptions& o);

// Every step with two or more edges of every scene (the model's neighbourhood rule, or `rule`).
RateCheck CheckRateReduction(const Predictor& model, const std::vector<Scene>& scenes, const Neighborhood* rule,
                             RateCheckOptions o);

std::string ToMarkdown(const RateCheck& c);
std::string ToJson(const RateCheck& c);

}  // namespace modescope
