#include "model/sigma_calibration.h"

#include "base/user_error.h"

namespace modescope {

std::vector<SpreadTrial> TrySigmaScales(Predictor& model, const std::vector<Window>& windows,
                                        const std::vector<double>& scales, int k, uint64_t seed,
                                        const std::function<void(const SpreadTrial&)>& on_trial) {
  CheckUser(!scales.empty(), "--scales: expected at least one scale");
  CheckUser(!windows.empty(), "calibrate: no validation windows");
  std::vector<SpreadTrial> trials;
  for (double s : scales) {
    model.SetSampleSigmaScale(s);
    trials.push_back({s, Evaluate(model, windows, k, seed)});
    if (on_trial) on_trial(trials.back());
  }
  return trials;
}

const SpreadTrial& BestTrial(const std::vector<SpreadTrial>& trials) {
  CheckUser(!trials.empty(), "calibrate: no trials");
  const SpreadTrial* best = &trials.front();
  for (const SpreadTrial& t : trials)
    if (t.metrics.ade_ped < best->metrics.ade_ped) best = &t;
  return *best;
}

}  // namespace modescope
