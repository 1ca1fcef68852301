#include "analysis/rate_reduction_check.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>

#include "analysis/frame_modes.h"
#include "model/rate_reduction.h"
#include "base/user_error.h"

namespace modescope {

void RateCheckOptions::Check() const {
  CheckUser(partitions >= 1, "--partitions: expected at least 1 random partition per step");
  CheckUser(resamples >= 1, "--resamples: expected at least 1 bootstrap resample");
  CheckUser(eps2 > 0, "--eps2: expected a positive distortion");
}

namespace {

// Row e: edge e's slice of mode label[e] ([E, d] from [E, G * d]).
Eigen::MatrixXf SliceOfLabel(const Eigen::MatrixXf& slices, const std::vector<int>& label, int d) {
  Eigen::MatrixXf z(slices.rows(), d);
  for (Eigen::Index e = 0; e < slices.rows(); ++e) z.row(e) = slices.block(e, label[e] * d, 1, d);
  return z;
}

Eigen::MatrixXf MeanOfSlices(const Eigen::MatrixXf& slices, int modes, int d) {
  Eigen::MatrixXf z = Eigen::MatrixXf::Zero(slices.rows(), d);
  for (int g = 0; g < modes; ++g) z += slices.middleCols(g * d, d);
  return z / static_cast<float>(modes);
}

}  // namespace

StepRateReduction RateReductionAtStep(const StepEdgeSlices& step, int modes, const RateCheckOptions& o,
                                      std::mt19937_64& rng) {
  const int d = static_cast<int>(step.slices.cols()) / modes;
  const Eigen::MatrixXf shared = MeanOfSlices(step.slices, modes, d);
  auto own_of = [&](const std::vector<int>& label) {
    return o.own_is_shared ? shared : SliceOfLabel(step.slices, label, d);
  };
  StepRateReduction r;
  r.own_model = RateReductionOfRows(own_of(step.mode), step.mode, modes, o.eps2);
  r.shared_model = RateReductionOfRows(shared, step.mode, modes, o.eps2);
  std::vector<int> label = step.mode;
  for (int p = 0; p < o.partitions; ++p) {
    std::shuffle(label.begin(), label.end(), rng);  // the same mode counts, dealt at random
    r.own_random += RateReductionOfRows(own_of(label), label, modes, o.eps2) / o.partitions;
    r.shared_random += RateReductionOfRows(shared, label, modes, o.eps2) / o.partitions;
  }
  return r;
}

RateCheck SummariseRateCheck(const std::vector<StepRateReduction>& steps, long edges, int modes,
                             const RateCheckOptions& o) {
  RateCheck c;
  c.own_feature = o.own_is_shared ? "shared (mean of the G slices)" : "chosen slice";
  c.modes = modes;
  c.steps = static_cast<long>(steps.size());
  c.edges = edges;
  c.options = o;
  if (steps.empty()) return c;
  auto ratio_over = [&](const std::vector<size_t>& idx, bool own, double* model_mean, double* random_mean) {
    double m = 0, r = 0;
    for (size_t i : idx) {
      m += own ? steps[i].own_model : steps[i].shared_model;
      r += own ? steps[i].own_random : steps[i].shared_random;
    }
    if (model_mean) *model_mean = m / idx.size();
    if (random_mean) *random_mean = r / idx.size();
    return r != 0 ? m / r : 0.0;
  };
  std::vector<size_t> all(steps.size());
  std::iota(all.begin(), all.end(), 0);
  c.own.ratio = ratio_over(all, true, &c.own.model_mean, &c.own.random_mean);
  c.shared.ratio = ratio_over(all, false, &c.shared.model_mean, &c.shared.random_mean);
  // Percentile bootstrap over steps (resampled with replacement), one draw serving both features.
  std::mt19937_64 rng(o.seed ^ 0x5bd1e995ULL);
  std::uniform_int_distribution<size_t> pick(0, steps.size() - 1);
  std::vector<double> own, shared;
  std::vector<size_t> idx(steps.size());
  for (int b = 0; b < o.resamples; ++b) {
    for (size_t& i : idx) i = pick(rng);
    own.push_back(ratio_over(idx, true, nullptr, nullptr));
    shared.push_back(ratio_over(idx, false, nullptr, nullptr));
  }
  auto percentile = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
  };
  c.own.lo = percentile(own, 0.025);
  c.own.hi = percentile(own, 0.975);
  c.shared.lo = percentile(shared, 0.025);
  c.shared.hi = percentile(shared, 0.975);
  return c;
}

RateCheck CheckRateReduction(const Predictor& model, const std::vector<Scene>& scenes, const Neighborhood* rule,
                             RateCheckOptions o) {
  const ModelOptions& mo = model.Options();
  CheckUser(mo.UsesModes(), std::string("rate-check: the model has no modes (variant ") + Name(mo.variant) + ")");
  o.own_is_shared = mo.social_feature == SocialFeature::kShared;
  o.Check();
  std::mt19937_64 rng(o.seed);
  std::vector<StepRateReduction> steps;
  long edges = 0;
  for (const Scene& scene : scenes) {
    for (int t = 0; t < scene.num_steps; ++t) {
      const FrameModes f = ModesAtStep(model, scene, t, rule);
      if (f.edges.size() < 2) continue;
      StepEdgeSlices s;
      std::vector<std::pair<int, int>> pairs;
      for (const EdgeMode& e : f.edges) {
        pairs.emplace_back(e.agent, e.neighbor);
        s.mode.push_back(e.mode);
      }
      s.slices = model.ModeSlices(f.pos_m, f.offset_m, pairs);
      steps.push_back(RateReductionAtStep(s, mo.modes, o, rng));
      edges += static_cast<long>(pairs.size());
    }
  }
  return SummariseRateCheck(steps, edges, mo.modes, o);
}

std::string ToMarkdown(const RateCheck& c) {
  char buf[512];
  std::string out;
  std::snprintf(buf, sizeof buf,
                "%ld steps with two or more edges, %ld edges, %d modes; %d random partitions per step with the "
                "model's mode counts; eps^2 = %g\n\n",
                c.steps, c.edges, c.modes, c.options.partitions, c.options.eps2);
  out += buf;
  out += "| feature | R - R_c, model's partition | R - R_c, random partitions | ratio | 95 % interval |\n"
         "|---|---|---|---|---|\n";
  auto row = [&](const char* name, const FeatureRatio& f) {
    std::snprintf(buf, sizeof buf, "| %s | %.3f | %.3f | %.3f | %.3f-%.3f |\n", name, f.model_mean, f.random_mean,
                  f.ratio, f.lo, f.hi);
    out += buf;
  };
  row(("the social term's own: " + c.own_feature).c_str(), c.own);
  row("mode-independent: mean of the G slices", c.shared);
  out += "\nA ratio at 1 means the loss scores a random partition with the same mode counts as high as the "
         "model's own: it cannot see which edges share a mode.\n";
  return out;
}

std::string ToJson(const RateCheck& c) {
  auto feature = [](const FeatureRatio& f) {
    return nlohmann::json{{"model_mean", f.model_mean}, {"random_mean", f.random_mean}, {"ratio", f.ratio},
                          {"ratio_lo", f.lo}, {"ratio_hi", f.hi}};
  };
  nlohmann::json j = {{"steps", c.steps},
                      {"edges", c.edges},
                      {"modes", c.modes},
                      {"partitions", c.options.partitions},
                      {"eps2", c.options.eps2},
                      {"seed", c.options.seed},
                      {"resamples", c.options.resamples},
                      {"own_feature", c.own_feature},
                      {"own", feature(c.own)},
                      {"shared", feature(c.shared)}};
  return j.dump(2) + "\n";
}

}  // namespace modescope
