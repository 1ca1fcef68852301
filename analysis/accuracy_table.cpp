#include "analysis/accuracy_table.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "model/baselines.h"
#include "model/predictions/predictions.h"

namespace modescope {
namespace {

constexpr size_t kSingles = sizeof(kSingleForecasts) / sizeof(kSingleForecasts[0]);

AccuracyRow ScoreModel(const AccuracyRequest& r, const AccuracyTarget& t) {
  AccuracyRow row{t, {}, {}};
  Predictor model = Predictor::Load(t.model);
  if (r.sample_sigma_scale) model.SetSampleSigmaScale(*r.sample_sigma_scale);
  const auto windows = BuildFolderWindows(t.folder, model.Options().window);
  if (r.all_singles) {
    const SingleForecastMetrics sm = EvaluateSingleForecasts(model, windows, r.k, r.seed);
    row.metrics = sm.best_of_k;
    row.singles = sm.single;
  } else {
    row.metrics = Evaluate(model, windows, r.k, r.seed, 64, {}, r.single);
  }
  return row;
}

AccuracyRow ScoreBaseline(const AccuracyRequest& r, const AccuracyTarget& t) {
  const WindowOptions w;
  const auto windows = BuildFolderWindows(t.folder, w);
  std::vector<const Window*> ptrs;
  std::vector<Futures> futures;
  for (const Window& win : windows) {
    ptrs.push_back(&win);
    if (r.baseline == "cv") futures.push_back(PredictConstantVelocity(win, w.obs_steps, w.pred_steps));
    if (r.baseline == "kalman") futures.push_back(PredictKalman(win, w.obs_steps, w.pred_steps));
  }
  if (r.baseline == "cv-sampled")
    futures = PredictSampledConstantVelocity(windows, w.obs_steps, w.pred_steps, r.k, r.heading_sigma_deg, r.seed);
  return {t, ScoreFutures(ptrs, futures, w.obs_steps), {}};
}

AccuracyRow ScorePredictions(const AccuracyRequest& r, const AccuracyTarget& t) {
  const WindowOptions w;
  const auto windows = BuildFolderWindows(t.folder, w);
  Predictions read;
  if (!r.given_predictions) read = ReadPredictions(r.predictions);
  const Predictions& p = r.given_predictions ? *r.given_predictions : read;
  const MatchedPredictions m = MatchPredictions(p, windows, w.obs_steps, w.pred_steps, r.partial,
                                                r.single == SingleForecast::kSampleMean);
  AccuracyRow row{t, ScoreFutures(m.windows, m.futures, w.obs_steps), {}};
  row.left_out = m.left_out;
  return row;
}

// The six columns of a row, in the text table's order.
std::vector<double> Columns(const Metrics& m) {
  return {m.ade_ped, m.fde_ped, m.ade_joint, m.fde_joint, m.ade_k1, m.fde_k1};
}

std::vector<double> AverageColumns(const AccuracyTable& t) {
  std::vector<double> sum(6, 0.0);
  for (const AccuracyRow& row : t.rows) {
    const auto v = Columns(row.metrics);
    for (int i = 0; i < 6; ++i) sum[i] += v[i];
  }
  for (double& x : sum) x /= static_cast<double>(t.rows.size());
  return sum;
}

}  // namespace

AccuracyTable EvaluateAccuracy(const AccuracyRequest& request, const std::function<void(const AccuracyRow&)>& on_row) {
  AccuracyTable table{request, {}};
  for (const AccuracyTarget& t : request.targets) {
    table.rows.push_back(!request.predictions.empty() ? ScorePredictions(request, t)
                         : request.baseline.empty()    ? ScoreModel(request, t)
                                                       : ScoreBaseline(request, t));
    if (on_row) on_row(table.rows.back());
  }
  return table;
}

std::string TextHeader() {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%-6s %-5s %7s %8s %8s   %s   %s   %s\n", "set", "split", "windows", "agents", "K",
                "ADE/FDE per-ped", "ADE/FDE joint", "ADE/FDE K=1");
  return buf;
}

std::string ToText(const AccuracyRow& row, bool all_singles) {
  const Metrics& m = row.metrics;
  const auto v = Columns(m);
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-6s %-5s %7ld %8ld %8d   %.3f / %.3f     %.3f / %.3f   %.3f / %.3f\n",
                row.target.set.c_str(), row.target.split.c_str(), m.windows, m.agents, m.k, v[0], v[1], v[2], v[3], v[4],
                v[5]);
  std::string text = buf;
  if (!all_singles) return text;
  // In name order, as the JSON object lists them.
  std::vector<std::pair<std::string, PointMetrics>> named;
  for (size_t s = 0; s < row.singles.size(); ++s) named.push_back({Name(kSingleForecasts[s]), row.singles[s]});
  std::sort(named.begin(), named.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [name, p] : named) {
    std::snprintf(buf, sizeof buf, "         single %-12s %.3f / %.3f\n", name.c_str(), p.ade, p.fde);
    text += buf;
  }
  return text;
}

std::string TextAverage(const AccuracyTable& t) {
  if (!t.request.average || t.rows.empty()) return "";
  const auto a = AverageColumns(t);
  const std::string split = t.rows.front().target.split;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-6s %-5s %7s %8s %8s   %.3f / %.3f     %.3f / %.3f   %.3f / %.3f\n", "avg",
                split.c_str(), "", "", "", a[0], a[1], a[2], a[3], a[4], a[5]);
  return buf;
}

std::string ToJson(const AccuracyTable& t) {
  const AccuracyRequest& r = t.request;
  nlohmann::json rows = nlohmann::json::array();
  std::vector<double> single_sum(2 * kSingles, 0.0);
  for (const AccuracyRow& row : t.rows) {
    const Metrics& m = row.metrics;
    rows.push_back({{"set", row.target.set}, {"split", row.target.split}, {"windows", m.windows}, {"agents", m.agents},
                    {"k", m.k}, {"ade_per_pedestrian", m.ade_ped}, {"fde_per_pedestrian", m.fde_ped},
                    {"ade_joint", m.ade_joint}, {"fde_joint", m.fde_joint}, {"ade_k1", m.ade_k1}, {"fde_k1", m.fde_k1}});
    if (!r.predictions.empty()) rows.back()["left_out_windows"] = row.left_out;
    if (!r.all_singles) continue;
    nlohmann::json singles;
    for (size_t s = 0; s < row.singles.size(); ++s) {
      singles[Name(kSingleForecasts[s])] = {{"ade", row.singles[s].ade}, {"fde", row.singles[s].fde}};
      single_sum[2 * s] += row.singles[s].ade;
      single_sum[2 * s + 1] += row.singles[s].fde;
    }
    rows.back()["single_forecasts"] = singles;
  }
  nlohmann::json j = {{"model", r.label}, {"seed", r.seed}, {"sets", rows}};
  if (!r.predictions.empty()) {
    j["predictions"] = r.predictions;
    j["single"] = r.single == SingleForecast::kSampleMean ? "mean" : "sample 0";
  } else if (r.baseline.empty()) {
    j["single"] = r.all_singles ? "all" : Name(r.single);
  }
  if (r.baseline == "cv-sampled") j["heading_sigma_deg"] = r.heading_sigma_deg;
  if (r.average && !t.rows.empty()) {
    const double n = static_cast<double>(t.rows.size());
    if (r.all_singles) {
      nlohmann::json avg;
      for (size_t s = 0; s < kSingles; ++s)
        avg[Name(kSingleForecasts[s])] = {{"ade", single_sum[2 * s] / n}, {"fde", single_sum[2 * s + 1] / n}};
      j["single_forecasts_average"] = avg;
    }
    const auto a = AverageColumns(t);
    j["average"] = {{"ade_per_pedestrian", a[0]}, {"fde_per_pedestrian", a[1]}, {"ade_joint", a[2]},
                    {"fde_joint", a[3]},          {"ade_k1", a[4]},             {"fde_k1", a[5]}};
  }
  return j.dump(2) + "\n";
}

}  // namespace modescope
