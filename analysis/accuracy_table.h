#pragma once
// The accuracy of a model or a baseline on one or more splits (`eval`): one row per
// split with best-of-K in both conventions and K = 1, every single-forecast option on
// request, the average over the rows, as text or JSON.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/social_share.h"
#include "model/data/collisions.h"
#include "model/evaluate.h"
#include "model/predictor.h"

namespace modescope {

struct Predictions;  // model/data/predictions/predictions.h

struct AccuracyTarget {
  std::string set, split;  // a shipped set's split, or "-" and the folder given
  std::string folder;      // the scenes scored
  std::string model;       // the checkpoint (empty for a baseline)
};

// How a caller names its options in messages: the CLI's flags ("--k", "--model"), or Python's keyword
// arguments ("k", "model=").
struct OptionStyle {
  bool cli = true;
  std::string Subject(const std::string& option) const;  // "--heading-sigma" / "heading_sigma"
  std::string Ref(const std::string& option) const;      // "--model" / "model="
};

struct AccuracyRequest {
  std::string label;  // what is scored, as the JSON names it (the --model pattern or the baseline)
  std::vector<AccuracyTarget> targets;
  std::string baseline;                     // cv, kalman, cv-sampled; empty: the targets' models
  // Instead of a model or baseline: another predictor's forecasts (model/data/predictions/predictions.h),
  // K = 1 from sample 0 (or the samples' mean with single kSampleMean); with `partial`, windows
  // without predictions are left out and counted.
  std::string predictions;
  // The same already in memory (the Python module's arrays): scored instead of reading the file;
  // `predictions` then only names them.
  std::shared_ptr<const Predictions> given_predictions;
  // With given predictions (the Python module's arrays): each window's single forecast, [agent][step][xy]
  // per window of the target in eval's order, for the K = 1 columns. Without them and with no_single,
  // arrays carry no single forecast and the K = 1 columns are left empty (null) rather than sample 0's.
  std::shared_ptr<const std::vector<std::vector<float>>> given_singles;
  bool no_single = false;
  bool partial = false;
  double heading_sigma_deg = 25;            // cv-sampled
  int k = 20;
  uint64_t seed = 1;
  SingleForecast single = kDefaultSingleForecast;
  bool all_singles = false;                 // score every single-forecast option from the same draws
  std::optional<double> sample_sigma_scale;  // overrides each checkpoint's
  bool average = false;                     // add the mean over the rows (--all)
  CollisionOptions collisions;              // Col-I and Col-II (model/data/collisions.h)
  // A model's forecasts also with every neighbour left out, on the same draws (analysis/social_share.h).
  bool alone = false;
  BootstrapOptions bootstrap;               // the social share's interval
  // One check for the CLI and the Python module: UserError naming the option at fault in the caller's
  // style. (Which of a model, a baseline and predictions was given, and how, the caller checks first.)
  void Check(const OptionStyle& style) const;
};

struct AccuracyRow {
  AccuracyTarget target;
  Metrics metrics;
  std::vector<PointMetrics> singles;  // per kSingleForecasts entry, with all_singles
  long left_out = 0;                  // predictions: the data's windows without any (partial)
  // predictions: agent-windows whose forecast starts implausibly far from the last observed position
  // (MatchedPredictions::far_starts), and of how many.
  long far_starts = 0, starts = 0;
  CollisionRates collisions;          // of the futures scored (K = 1 and over the K samples)
  std::optional<SocialShare> alone;   // with request.alone
  CollisionRates alone_collisions;    // of the forecasts alone
};

struct AccuracyTable {
  AccuracyRequest request;
  std::vector<AccuracyRow> rows;
};

// Scores every target in order; `on_row` sees each row as it is done (the text table prints as it goes).
AccuracyTable EvaluateAccuracy(const AccuracyRequest& request, const std::function<void(const AccuracyRow&)>& on_row = {});

std::string TextHeader();
std::string ToText(const AccuracyRow& row, bool all_singles);
std::string TextAverage(const AccuracyTable& table);  // empty without request.average
// A warning line for a predictions row whose forecasts mostly start far from the last observed
// positions (swapped x and y, another frame or unit); empty otherwise.
std::string FarStartWarning(const AccuracyRow& row, const std::string& predictions);
std::string ToJson(const AccuracyTable& table);

}  // namespace modescope
