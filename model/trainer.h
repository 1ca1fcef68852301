#pragma once
// Training on a leave-one-out set: train/ windows, model selection on val/.
#include <functional>
#include <string>

#include "model/distributed/rank_options.h"
#include "model/model_options.h"

namespace modescope {

struct TrainOptions {
  std::string set = "zara1";
  std::string data_root;        // holds <set>/train and <set>/val
  // How the provenance names data_root (the data files are recorded relative to it): as the user gave it,
  // or the shipped data's name; empty: data_root itself.
  std::string data_root_shown;
  // Any split layout instead: folders (or files) of training and validation scenes;
  // both or neither. The checkpoint records train_dir as the data it was trained on.
  std::string train_dir, val_dir;
  std::string out_dir;          // run folder: last.pt, best.pt, optimizer.pt, train.log
  int epochs = 200;
  uint64_t seed = 1;
  int batch = 8;                // windows per step
  double lr = 1e-3;             // RMSprop
  // kCosine anneals the rate from lr at epoch 1 towards 0 at the end of epoch `epochs`,
  // so the last epochs settle instead of jumping between val minima.
  enum class LrSchedule { kConstant, kCosine } lr_schedule = LrSchedule::kConstant;
  double clip = 10.0;           // gradient-norm clip
  int val_k = 20;               // samples for the model-selection ADE
  uint64_t val_seed = 12345;    // fixed, so epochs are compared on the same draws
  // Scheduled sampling: the share of batches that run free (feed back their own
  // predictions) ramps linearly from 0 to free_run_max over free_run_warmup epochs.
  double free_run_max = 0.0;  // off by default: measured to hurt best-of-20 (docs/MODEL.md)
  int free_run_warmup = 10;
  // Augmentation: each training window turned by its own uniform random angle about the
  // origin (edges, radius and losses are invariant; the absolute heading is not).
  bool rotate = false;
  // A social-term schedule: from epoch late_beta_from on, L_social weighs late_beta instead
  // of model.beta, so the modes are pushed apart only after the mixture has settled
  // (docs/MODES.md). 0: no schedule.
  int late_beta_from = 0;
  double late_beta = 0.0;
  // The anchor term (ModelOptions::anchor) weighs in epochs 1..anchor_epochs only (0: throughout),
  // so that the memberships start from the reference partition and the social term takes over.
  int anchor_epochs = 0;
  // Weight of the rollout term beside L_mdn (internal: TeacherOutput::rollout; docs/MODEL.md): the mean
  // distance of the fed-back single forecast to the truth, with its gradient. 0: none.
  double rollout = 0.0;
  // What picks best.pt on val (docs/MODEL.md, "Choosing the epoch"): best-of-K ADE (val_k samples, per
  // pedestrian), the single forecast's ADE (the default single forecast, kDefaultSingleForecast), or
  // their mean. The checkpoint's val_ade is that number.
  enum class SelectBy { kBestOfK, kSingle, kMix } select_by = SelectBy::kBestOfK;
  long max_windows = 0;         // use only the first N train/val windows (0: all); for tests and benches
  bool resume = false;
  std::string command;          // stored in checkpoints
  // Checked before every batch; when it returns true training stops with a UserError,
  // leaving the files of the last complete epoch (Ctrl-C in `modescope train`).
  std::function<bool()> stop_requested;
  // A data-parallel run (docs/DISTRIBUTED.md): each rank takes its share of every batch;
  // rank 0 validates, logs and writes the run folder.
  RankOptions ranks;
  ModelOptions model;
  void Check() const;
};

struct EpochReport {
  int epoch = 0;
  double mdn = 0, social = 0, grad_norm = 0, val_ade = 0, val_fde = 0, seconds = 0, eta_s = 0;
  double val_single_ade = 0, val_single_fde = 0;  // the default single forecast's, same pass
  double rollout = 0;                             // the rollout term's mean (0 when it does not weigh)
  double nce = 0;                                 // the contrastive social term's mean (0 when it does not weigh)
  double selection = 0;                           // what select_by compares
  bool best = false;
};

// Parses --select-by (best-of-k, single, mix); throws UserError naming it.
TrainOptions::SelectBy ParseSelectBy(const std::string& name);
const char* Name(TrainOptions::SelectBy s);

// The number select_by compares, from one validation pass's ADEs.
double SelectionScore(TrainOptions::SelectBy s, double best_of_k_ade, double single_ade);

// The learning rate used throughout `epoch` (1-based) under o.lr_schedule.
double LearningRateAt(const TrainOptions& o, int epoch);

// The weight of L_social in L_all throughout `epoch` (1-based): model.beta, or late_beta
// from late_beta_from on.
double BetaAt(const TrainOptions& o, int epoch);

// The weight of the anchor term throughout `epoch` (1-based): model.anchor, or 0 after anchor_epochs.
double AnchorAt(const TrainOptions& o, int epoch);

// Trains, writing a checkpoint every epoch (atomically) and keeping the best
// on val ADE apart; `on_epoch` sees each epoch's report. Returns the last report.
EpochReport Train(const TrainOptions& options, const std::function<void(const EpochReport&)>& on_epoch = {});

}  // namespace modescope
