#include "analysis/accuracy_table.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "model/data/baselines.h"
#include "model/data/shipped_sets.h"
#include "model/data/predictions/predictions.h"

namespace modescope {

std::string OptionStyle::Subject(const std::string& option) const {
  if (cli) return "--" + option;
  std::string name = option;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

std::string OptionStyle::Ref(const std::string& option) const { return cli ? "--" + option : Subject(option) + "="; }

void AccuracyRequest::Check(const OptionStyle& style) const {
  CheckUser(k >= 1, style.Subject("k") + ": expected at least 1 sample, got " + std::to_string(k));
  CheckUser(heading_sigma_deg >= 0, style.Subject("heading-sigma") + ": expected a non-negative angle in degrees");
  CheckUser(baseline.empty() || baseline == "cv" || baseline == "kalman" || baseline == "cv-sampled",
            style.Subject("baseline") + ": expected cv, kalman or cv-sampled, got \"" + baseline + "\"");
  const bool given = !predictions.empty() || given_predictions;
  const bool model = !given && baseline.empty();
  CheckUser(!partial || given, style.Subject("partial") + ": needs " + (style.cli ? "--predictions FILE" : "predictions"));
  CheckUser(!all_singles || model, style.Subject("single") + " all: needs " + style.Ref("model"));
  CheckUser(!alone || model, style.Subject("alone") + ": needs " + style.Ref("model") +
                                 " (it leaves out the model's own edges)");
  CheckUser(!alone || !all_singles, style.Subject("alone") + ": not with " + style.Subject("single") + " all");
  collisions.Check();
  for (const AccuracyTarget& t : targets) {
    if (t.set == "-") continue;  // a folder of the user's own
    CheckUser(IsShippedSet(t.set), style.Subject("set") + ": expected " + ShippedSetsText() + ", got \"" + t.set + "\"");
    CheckUser(t.split == "test" || t.split == "val" || t.split == "train",
              style.Subject("split") + ": expected test, val or train, got \"" + t.split + "\"");
  }
}
namespace {

constexpr size_t kSingles = sizeof(kSingleForecasts) / sizeof(kSingleForecasts[0]);

std::vector<const Window*> Pointers(const std::vector<Window>& windows) {
  std::vector<const Window*> ptrs;
  for (const Window& w : windows) ptrs.push_back(&w);
  return ptrs;
}

AccuracyRow ScoreModel(const AccuracyRequest& r, const AccuracyTarget& t) {
  AccuracyRow row;
  row.target = t;
  Predictor model = Predictor::Load(t.model);
  if (r.sample_sigma_scale) model.SetSampleSigmaScale(*r.sample_sigma_scale);
  const auto windows = BuildFolderWindows(t.folder, model.Options().window);
  if (r.all_singles) {
    const SingleForecastMetrics sm = EvaluateSingleForecasts(model, windows, r.k, r.seed, 64, r.collisions);
    row.metrics = sm.best_of_k;
    row.singles = sm.single;
    row.collisions = sm.collisions;
  } else {
    // Evaluate's own draws (SampleWindows), kept for the collisions.
    const std::vector<Futures> futures = SampleWindows(model, windows, r.k, r.seed, 64, r.single);
    const std::vector<const Window*> ptrs = Pointers(windows);
    row.metrics = ScoreFutures(ptrs, futures, model.Options().window.obs_steps);
    row.collisions = ScoreCollisions(ptrs, futures, model.Options().window.obs_steps, r.collisions);
    if (r.alone) {
      const std::vector<Futures> alone = SampleWindows(model, windows, r.k, r.seed, 64, r.single, NoEdges());
      row.alone = MeasureSocialShare(ptrs, futures, alone, model.Options().window.obs_steps, r.bootstrap);
      row.alone_collisions = ScoreCollisions(ptrs, alone, model.Options().window.obs_steps, r.collisions);
    }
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
  AccuracyRow row;
  row.target = t;
  row.metrics = ScoreFutures(ptrs, futures, w.obs_steps);
  row.collisions = ScoreCollisions(ptrs, futures, w.obs_steps, r.collisions);
  return row;
}

AccuracyRow ScorePredictions(const AccuracyRequest& r, const AccuracyTarget& t) {
  const WindowOptions w;
  const auto windows = BuildFolderWindows(t.folder, w);
  Predictions read;
  if (!r.given_predictions) read = ReadPredictions(r.predictions);
  const Predictions& p = r.given_predictions ? *r.given_predictions : read;
  MatchedPredictions m = MatchPredictions(p, windows, w.obs_steps, w.pred_steps, r.partial,
                                          r.single == SingleForecast::kSampleMean);
  if (r.given_singles) {
    CheckUser(r.given_singles->size() == windows.size(),
              "singles: " + std::to_string(r.given_singles->size()) + " arrays for " + std::to_string(windows.size()) +
                  " windows (one per window, in order)");
    for (size_t i = 0; i < m.windows.size(); ++i) {
      const size_t wi = static_cast<size_t>(m.windows[i] - windows.data());
      const std::vector<float>& single = (*r.given_singles)[wi];
      CheckUser(single.size() == m.futures[i].most_likely_m.size(),
                "singles[" + std::to_string(wi) + "]: expected shape (" + std::to_string(m.futures[i].agents) + ", " +
                    std::to_string(w.pred_steps) + ", 2)");
      m.futures[i].most_likely_m = single;
    }
  }
  AccuracyRow row;
  row.target = t;
  row.metrics = ScoreFutures(m.windows, m.futures, w.obs_steps);
  row.collisions = ScoreCollisions(m.windows, m.futures, w.obs_steps, r.collisions);
  row.left_out = m.left_out;
  row.far_starts = m.far_starts;
  row.starts = m.starts;
  return row;
}

// The six columns of a row, in the text table's order.
std::vector<double> Columns(const Metrics& m) {
  return {m.ade_ped, m.fde_ped, m.ade_joint, m.fde_joint, m.ade_k1, m.fde_k1};
}

// The collision columns, in the text table's order (shares).
std::vector<double> CollisionColumns(const CollisionRates& c) { return {c.col1, c.col2, c.col1_k, c.col2_k, c.truth}; }
constexpr int kColumns = 6, kCollisionColumns = 5;

// The accuracy columns, then the collision columns, averaged over the rows.
std::vector<double> AverageColumns(const AccuracyTable& t) {
  std::vector<double> sum(kColumns + kCollisionColumns, 0.0);
  for (const AccuracyRow& row : t.rows) {
    auto v = Columns(row.metrics);
    const auto c = CollisionColumns(row.collisions);
    v.insert(v.end(), c.begin(), c.end());
    for (int i = 0; i < kColumns + kCollisionColumns; ++i) sum[i] += v[i];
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
  std::snprintf(buf, sizeof buf, "%-6s %-5s %7s %8s %8s   %s   %s   %s   %s   %s   %s\n", "set", "split", "windows",
                "agents", "K", "ADE/FDE per-ped", "ADE/FDE joint", "ADE/FDE K=1", "Col-I/II K=1 %", "Col-I/II K %",
                "Col truth %");
  return buf;
}

std::string ToText(const AccuracyRow& row, bool all_singles) {
  const Metrics& m = row.metrics;
  const auto v = Columns(m);
  char buf[256];
  const auto c = CollisionColumns(row.collisions);
  std::snprintf(buf, sizeof buf,
                "%-6s %-5s %7ld %8ld %8d   %.3f / %.3f     %.3f / %.3f   %.3f / %.3f   %5.1f / %5.1f    %5.1f / %5.1f  "
                "%6.1f\n",
                row.target.set.c_str(), row.target.split.c_str(), m.windows, m.agents, m.k, v[0], v[1], v[2], v[3], v[4],
                v[5], 100 * c[0], 100 * c[1], 100 * c[2], 100 * c[3], 100 * c[4]);
  std::string text = buf;
  if (row.alone) {
    const SocialShare& a = *row.alone;
    auto diff = [](const SocialShareStat& st) {
      char cell[96];
      std::snprintf(cell, sizeof cell, "%+.3f [%+.3f, %+.3f]", st.diff, st.ci.lo, st.ci.hi);
      return std::string(cell);
    };
    std::snprintf(buf, sizeof buf,
                  "         alone (no neighbours)      %.3f / %.3f                   %.3f / %.3f   %5.1f / %5.1f    "
                  "%5.1f / %5.1f\n",
                  a.min_ade.alone, a.min_fde.alone, a.ade_k1.alone, a.fde_k1.alone, 100 * row.alone_collisions.col1,
                  100 * row.alone_collisions.col2, 100 * row.alone_collisions.col1_k, 100 * row.alone_collisions.col2_k);
    text += buf;
    text += "         alone - modelled: ADE per-ped " + diff(a.min_ade) + ", K=1 " + diff(a.ade_k1) + "; FDE per-ped " +
            diff(a.min_fde) + ", K=1 " + diff(a.fde_k1) + " (95 % over " + std::to_string(a.blocks) +
            " blocks of windows)\n";
  }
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

std::string FarStartWarning(const AccuracyRow& row, const std::string& predictions) {
  // A few far starts are real (a track's jump, a slip of the annotation); a tenth is not.
  if (row.starts == 0 || row.far_starts * 10 < row.starts) return "";
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "warning: %s: %.0f %% of the forecasts (sample 0, %ld of %ld agent-windows) start more than %.0f m from "
                "the pedestrian's last observed position; a pedestrian walks about 0.5 m in a step. Swapped x and y, "
                "another coordinate frame or another unit?\n",
                predictions.c_str(), 100.0 * row.far_starts / row.starts, row.far_starts, row.starts, kFarStartM);
  return buf;
}

std::string TextAverage(const AccuracyTable& t) {
  if (!t.request.average || t.rows.empty()) return "";
  const auto a = AverageColumns(t);
  const std::string split = t.rows.front().target.split;
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "%-6s %-5s %7s %8s %8s   %.3f / %.3f     %.3f / %.3f   %.3f / %.3f   %5.1f / %5.1f    %5.1f / %5.1f  "
                "%6.1f\n",
                "avg", split.c_str(), "", "", "", a[0], a[1], a[2], a[3], a[4], a[5], 100 * a[6], 100 * a[7], 100 * a[8],
                100 * a[9], 100 * a[10]);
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
                    {"ade_joint", m.ade_joint}, {"fde_joint", m.fde_joint}, {"ade_k1", m.ade_k1}, {"fde_k1", m.fde_k1},
                    {"col1", row.collisions.col1}, {"col2", row.collisions.col2}, {"col1_k", row.collisions.col1_k},
                    {"col2_k", row.collisions.col2_k}, {"col_truth", row.collisions.truth}});
    if (r.no_single)
      for (const char* key : {"ade_k1", "fde_k1", "col1", "col2"}) rows.back()[key] = nullptr;
    if (!r.predictions.empty()) {
      rows.back()["left_out_windows"] = row.left_out;
      rows.back()["far_start_share"] = row.starts ? static_cast<double>(row.far_starts) / row.starts : 0.0;
    }
    if (row.alone) {
      nlohmann::json alone = ToJson(*row.alone);
      const CollisionRates& c = row.alone_collisions;
      alone["collisions"] = {{"col1", c.col1}, {"col2", c.col2}, {"col1_k", c.col1_k}, {"col2_k", c.col2_k}};
      rows.back()["alone"] = alone;
    }
    if (!r.all_singles) continue;
    nlohmann::json singles;
    for (size_t s = 0; s < row.singles.size(); ++s) {
      singles[Name(kSingleForecasts[s])] = {{"ade", row.singles[s].ade}, {"fde", row.singles[s].fde}};
      single_sum[2 * s] += row.singles[s].ade;
      single_sum[2 * s + 1] += row.singles[s].fde;
    }
    rows.back()["single_forecasts"] = singles;
  }
  // Another predictor's forecasts have no model and no sampling seed of ours: the file names them.
  nlohmann::json j = {{"sets", rows}};
  if (!r.predictions.empty()) {
    j["predictions"] = r.predictions;
    j["single"] = r.no_single                               ? "none: arrays without singles="
                  : r.given_singles                           ? "singles="
                  : r.single == SingleForecast::kSampleMean ? "mean"
                                                              : "sample 0";
  } else {
    j["model"] = r.label;
    j["seed"] = r.seed;
    if (r.baseline.empty()) j["single"] = r.all_singles ? "all" : Name(r.single);
  }
  if (r.baseline == "cv-sampled") j["heading_sigma_deg"] = r.heading_sigma_deg;
  j["collision_radius_m"] = r.collisions.person_radius_m;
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
                    {"fde_joint", a[3]},          {"ade_k1", a[4]},             {"fde_k1", a[5]},
                    {"col1", a[6]},               {"col2", a[7]},               {"col1_k", a[8]},
                    {"col2_k", a[9]},             {"col_truth", a[10]}};
  }
  return j.dump(2) + "\n";
}

}  // namespace modescope
