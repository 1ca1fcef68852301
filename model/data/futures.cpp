#include "model/data/futures.h"

#include <cmath>

#include "base/user_error.h"

namespace modescope {

SingleForecast ParseSingleForecast(const std::string& name) {
  for (SingleForecast s : kSingleForecasts)
    if (name == Name(s)) return s;
  throw UserError("--single: expected mode, mixture-mean, mean, likely or medoid, got \"" + name + "\"");
}

const char* Name(SingleForecast s) {
  switch (s) {
    case SingleForecast::kMode: return "mode";
    case SingleForecast::kMixtureMean: return "mixture-mean";
    case SingleForecast::kSampleMean: return "mean";
    case SingleForecast::kLikelySample: return "likely";
    case SingleForecast::kMedoid: return "medoid";
  }
  return "mode";
}

std::vector<float> SingleForecastFromSamples(const Futures& f, SingleForecast single) {
  CheckUser(single == SingleForecast::kSampleMean || single == SingleForecast::kMedoid ||
                (single == SingleForecast::kLikelySample &&
                 f.log_density.size() == static_cast<size_t>(f.k) * f.agents),
            std::string("the single forecast '") + Name(single) + "' cannot be made from these samples alone");
  const int k = f.k, n = f.agents, pred = f.pred_steps;
  std::vector<float> out(static_cast<size_t>(n) * pred * 2, 0.f);
  for (int a = 0; a < n; ++a) {
    int pick = -1;
    if (single == SingleForecast::kLikelySample) {
      pick = 0;
      for (int s = 1; s < k; ++s)
        if (f.log_density[s * n + a] > f.log_density[pick * n + a]) pick = s;
    } else if (single == SingleForecast::kMedoid) {
      double best = 0;
      for (int s = 0; s < k; ++s) {
        double sum = 0;
        for (int q = 0; q < k; ++q)
          for (int t = 0; t < pred; ++t)
            sum += std::hypot(f.At(s, a, t, 0) - f.At(q, a, t, 0), f.At(s, a, t, 1) - f.At(q, a, t, 1));
        if (pick < 0 || sum < best) {
          pick = s;
          best = sum;
        }
      }
    }
    for (int t = 0; t < pred; ++t)
      for (int xy = 0; xy < 2; ++xy) {
        float v = 0;
        if (pick >= 0) {
          v = f.At(pick, a, t, xy);
        } else {
          double sum = 0;
          for (int s = 0; s < k; ++s) sum += f.At(s, a, t, xy);
          v = static_cast<float>(sum / k);
        }
        out[(static_cast<size_t>(a) * pred + t) * 2 + xy] = v;
      }
  }
  return out;
}

}  // namespace modescope
