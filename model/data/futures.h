#pragma once
// K sampled futures of a window's agents and their single forecast: what any predictor gives (the
// model, a baseline, a predictions file) and every score reads. No LibTorch.
#include <string>
#include <vector>

namespace modescope {

// How the one forecast of each agent is made (docs/MODEL.md, "A single forecast").
enum class SingleForecast {
  kMode,          // "mode": the most probable component's mean at each step, fed back (the paper's V2)
  kMixtureMean,   // "mixture-mean": the mixture's mean at each step, fed back
  kSampleMean,    // "mean": the mean of the K sampled futures (the predictive mean)
  kLikelySample,  // "likely": the sample with the largest density under the model's own mixtures
  kMedoid,        // "medoid": the sample with the least summed ADE to the other samples
};
// The default: of the five, the mixture's mean fed back has the best single-forecast ADE on the
// val split of all five sets (docs/RESULTS.md, "A single forecast"); the paper's V2 is kMode.
constexpr SingleForecast kDefaultSingleForecast = SingleForecast::kMixtureMean;
// Parses a name above; throws UserError naming --single.
SingleForecast ParseSingleForecast(const std::string& name);
const char* Name(SingleForecast s);
constexpr SingleForecast kSingleForecasts[] = {SingleForecast::kMode, SingleForecast::kMixtureMean,
                                               SingleForecast::kSampleMean, SingleForecast::kLikelySample,
                                               SingleForecast::kMedoid};

// K sampled futures of every agent of a window.
struct Futures {
  int k = 0, agents = 0, pred_steps = 0;
  std::vector<float> pos_m;          // [k][agent][step][xy]
  std::vector<float> most_likely_m;  // [agent][step][xy], the single (K = 1) forecast, by Sample's `single`
  std::vector<float> log_density;    // [k][agent]: each sample's log density under the model (empty for baselines)
  float At(int sample, int agent, int step, int xy) const {
    return pos_m[((static_cast<size_t>(sample) * agents + agent) * pred_steps + step) * 2 + xy];
  }
  float MostLikely(int agent, int step, int xy) const {
    return most_likely_m[(static_cast<size_t>(agent) * pred_steps + step) * 2 + xy];
  }
};

// The single forecast of each agent [agent][step][xy] made from f's K samples: kSampleMean,
// kLikelySample (needs f.log_density) or kMedoid; the others need the model (Predictor::Sample).
std::vector<float> SingleForecastFromSamples(const Futures& f, SingleForecast single);

}  // namespace modescope
