#include "model/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include "base/atomic_file.h"
#include "base/digest.h"
#include "base/user_error.h"
#include "model/data/train_log.h"
#include "model/distributed/ranks.h"
#include "model/evaluate.h"
#include "model/internal/predictor_impl.h"
#include "model/internal/train_step.h"
#include "model/predictor.h"
#include "model/provenance.h"
#include "model/data/scene.h"

namespace modescope {
namespace {

namespace fs = std::filesystem;

std::vector<Window> LoadWindows(const std::string& folder, const WindowOptions& w, long max_windows) {
  std::vector<Window> windows = BuildFolderWindows(folder, w);
  if (max_windows > 0 && static_cast<long>(windows.size()) > max_windows) windows.resize(max_windows);
  return windows;
}

// The optimizer's state as bytes, built in memory so that the file is written through the one
// checked writer: LibTorch's own file writer throws from its destructor on a full disk.
std::string SerializedOptimizer(const torch::optim::Optimizer& optimizer, const std::string& path) {
  std::ostringstream bytes;
  try {
    torch::serialize::OutputArchive archive;
    optimizer.save(archive);
    archive.save_to(bytes);
  } catch (const c10::Error&) {
    throw UserError(path + ": cannot serialise the optimizer's state");
  }
  return bytes.str();
}


// The log's complete lines of epochs up to `last_epoch` (a killed run may have
// logged an epoch whose checkpoint never landed, or left a torn line), with its
// "# " provenance lines; a log from before them starts at the header.
std::string LogUpTo(const std::string& path, int last_epoch) {
  std::ifstream in(path);
  std::string comments, rows, line;
  while (std::getline(in, line)) {
    if (in.eof()) break;  // no newline after it: torn
    if (line.rfind("#", 0) == 0) {
      comments += line + "\n";
      continue;
    }
    if (line + "\n" == TrainLogHeader()) continue;
    size_t used = 0;
    int epoch = 0;
    try {
      epoch = std::stoi(line, &used);
    } catch (const std::exception&) {
      break;
    }
    // Seven commas: a row from before the single forecast's columns.
    const auto commas = std::count(line.begin(), line.end(), ',');
    if (used == 0 || line[used] != ',' || epoch > last_epoch || (commas != 9 && commas != 7)) break;
    rows += line + "\n";
  }
  return comments + TrainLogHeader() + rows;
}

std::string LogLine(const EpochReport& r) {
  std::ostringstream o;
  o << r.epoch << "," << r.mdn << "," << r.social << "," << r.grad_norm << "," << r.val_ade << "," << r.val_fde << ","
    << r.seconds << "," << (r.best ? 1 : 0) << "," << r.val_single_ade << "," << r.val_single_fde << "\n";
  return o.str();
}

std::string OptimizerPath(const std::string& out_dir, int epoch) {
  return out_dir + "/optimizer-" + std::to_string(epoch) + ".pt";
}

// Temporary files a killed run left behind (the checkpoints under their final names are complete).
void RemoveStaleTemporaries(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) fs::remove(e.path(), ec);
  }
}

// The seed of one window's Gumbel noise: its place in the epoch's order, so that
// every rank of a run draws the same noise for it (internal/train_step.h).
uint64_t WindowNoiseSeed(uint64_t seed, int epoch, size_t position) {
  return (seed * 1000003ull + static_cast<uint64_t>(epoch)) * 1000003ull + position + 0x5eedull;
}

// What every rank of a run must share, one "key=value" per line (Ranks::CheckSameEverywhere).
std::string RunFingerprint(const TrainOptions& o, const std::string& trained_on, const std::string& checksum,
                           size_t train_windows, size_t val_windows, int start_epoch, const std::string& weights) {
  std::ostringstream f;
  f << "the training data=" << trained_on << " (checksum " << checksum << ", " << train_windows << " windows)\n"
    << "the validation windows=" << val_windows << "\n"
    << "--epochs=" << o.epochs << "\n--seed=" << o.seed << "\n--batch=" << o.batch << "\n--lr=" << o.lr
    << "\n--lr-schedule=" << static_cast<int>(o.lr_schedule) << "\n--clip=" << o.clip
    << "\n--free-run=" << o.free_run_max << "/" << o.free_run_warmup << "\n--rotate=" << o.rotate
    << "\n--late-beta=" << o.late_beta << " from " << o.late_beta_from << "\n--anchor-epochs=" << o.anchor_epochs
    << "\n--rollout=" << o.rollout << "\n--select-by=" << Name(o.select_by)
    << "\n--max-windows=" << o.max_windows << "\nthe model options=" << o.model.ToJson()
    << "\nthe epoch it resumes after=" << start_epoch - 1 << "\nthe starting weights=" << weights << "\n";
  return f.str();
}

std::string RankCount(int n) { return n == 1 ? "one process" : std::to_string(n) + " ranks"; }

// The validation pass shared by the ranks: each samples every W-th of Evaluate's chunks with
// Evaluate's seeds, and one all-reduce adds up their sums, so every rank has the whole pass's metrics.
Metrics ValidateOverRanks(const Predictor& model, const std::vector<Window>& val, int k, uint64_t seed, Ranks& ranks) {
  Metrics part = EvaluatePart(model, val, k, seed, ranks.rank(), ranks.size());
  auto sums = torch::tensor({part.ade_ped, part.fde_ped, part.ade_joint, part.fde_joint, part.ade_k1, part.fde_k1,
                             static_cast<double>(part.agents), static_cast<double>(part.windows)},
                            torch::kDouble);
  ranks.SumInPlace(sums);
  Metrics all;
  all.k = k;
  all.ade_ped = sums[0].item<double>();
  all.fde_ped = sums[1].item<double>();
  all.ade_joint = sums[2].item<double>();
  all.fde_joint = sums[3].item<double>();
  all.ade_k1 = sums[4].item<double>();
  all.fde_k1 = sums[5].item<double>();
  all.agents = static_cast<long>(sums[6].item<double>());
  all.windows = static_cast<long>(sums[7].item<double>());
  return MeansOf(all);
}

}  // namespace

void TrainOptions::Check() const {
  CheckUser(!out_dir.empty(), "--out: expected a run folder");
  CheckUser(epochs >= 1, "--epochs: expected at least 1, got " + std::to_string(epochs));
  CheckUser(batch >= 1, "--batch: expected at least 1, got " + std::to_string(batch));
  CheckUser(lr > 0, "--lr: expected a positive learning rate");
  CheckUser(clip > 0, "--clip: expected a positive gradient-norm bound");
  CheckUser(val_k >= 1, "--val-k: expected at least 1");
  CheckUser(free_run_max >= 0 && free_run_max <= 1, "--free-run: expected a share in [0, 1]");
  CheckUser(free_run_warmup >= 1, "--free-run-warmup: expected at least 1 epoch");
  CheckUser(late_beta_from >= 0, "--late-beta-from: expected an epoch (0: no schedule)");
  CheckUser(late_beta >= 0, "--late-beta: expected a non-negative weight");
  CheckUser(late_beta == 0 || late_beta_from > 0, "--late-beta: needs --late-beta-from EPOCH, the first epoch it weighs");
  CheckUser(late_beta_from == 0 || model.UsesSocialLoss(),
            "--late-beta-from: needs the social loss from the start (--variant v1 with --beta > 0)");
  CheckUser(anchor_epochs >= 0, "--anchor-epochs: expected an epoch count (0: throughout)");
  CheckUser(anchor_epochs == 0 || model.anchor > 0, "--anchor-epochs: needs --anchor WEIGHT");
  CheckUser(rollout >= 0 && std::isfinite(rollout), "--rollout: expected a non-negative weight");
  CheckUser(train_dir.empty() == val_dir.empty(),
            train_dir.empty() ? "--val: needs --train DIR" : "--train: needs --val DIR (the best epoch is chosen on it)");
  model.Check();
  ranks.Check();
}

TrainOptions::SelectBy ParseSelectBy(const std::string& name) {
  if (name == "best-of-k") return TrainOptions::SelectBy::kBestOfK;
  if (name == "single") return TrainOptions::SelectBy::kSingle;
  if (name == "mix") return TrainOptions::SelectBy::kMix;
  throw UserError("--select-by: expected best-of-k, single or mix, got '" + name + "'");
}

const char* Name(TrainOptions::SelectBy s) {
  switch (s) {
    case TrainOptions::SelectBy::kBestOfK: return "best-of-k";
    case TrainOptions::SelectBy::kSingle: return "single";
    case TrainOptions::SelectBy::kMix: return "mix";
  }
  return "?";
}

double SelectionScore(TrainOptions::SelectBy s, double best_of_k_ade, double single_ade) {
  switch (s) {
    case TrainOptions::SelectBy::kBestOfK: return best_of_k_ade;
    case TrainOptions::SelectBy::kSingle: return single_ade;
    case TrainOptions::SelectBy::kMix: return 0.5 * (best_of_k_ade + single_ade);
  }
  return best_of_k_ade;
}

double LearningRateAt(const TrainOptions& o, int epoch) {
  if (o.lr_schedule == TrainOptions::LrSchedule::kConstant) return o.lr;
  return o.lr * 0.5 * (1.0 + std::cos(M_PI * (epoch - 1.0) / o.epochs));
}

double BetaAt(const TrainOptions& o, int epoch) {
  return o.late_beta_from > 0 && epoch >= o.late_beta_from ? o.late_beta : o.model.beta;
}

double AnchorAt(const TrainOptions& o, int epoch) {
  return o.anchor_epochs > 0 && epoch > o.anchor_epochs ? 0.0 : o.model.anchor;
}

EpochReport Train(const TrainOptions& o, const std::function<void(const EpochReport&)>& on_epoch) {
  o.Check();
  const bool own_layout = !o.train_dir.empty();
  const std::string train_dir = own_layout ? o.train_dir : o.data_root + "/" + o.set + "/train";
  const std::string val_dir = own_layout ? o.val_dir : o.data_root + "/" + o.set + "/val";
  if (own_layout) {
    CheckUser(fs::exists(train_dir), "--train: no such folder or file " + train_dir);
    CheckUser(fs::exists(val_dir), "--val: no such folder or file " + val_dir);
  } else {
    CheckUser(fs::is_directory(train_dir), "--set: no folder " + train_dir);
  }
  const std::vector<std::string> train_files = ListSceneFiles(train_dir);
  const std::vector<Window> train = LoadWindows(train_dir, o.model.window, o.max_windows);
  const std::vector<Window> val = LoadWindows(val_dir, o.model.window, o.max_windows);
  CheckUser(!train.empty(), train_dir + ": no training windows");
  CheckUser(!val.empty(), val_dir + ": no validation windows (model selection needs them)");
  // What the checkpoint says it was trained on: the shipped set's name, or the folder given.
  const std::string trained_on = own_layout ? train_dir : o.set;
  std::unique_ptr<Ranks> ranks;
  if (o.ranks.Distributed()) ranks = std::make_unique<Ranks>(o.ranks);
  const bool writer = !ranks || ranks->rank() == 0;  // rank 0 validates, logs and writes the run folder
  fs::create_directories(o.out_dir);
  const std::string last_path = o.out_dir + "/last.pt", best_path = o.out_dir + "/best.pt";
  const std::string old_opt_path = o.out_dir + "/optimizer.pt", log_path = o.out_dir + "/train.log";

  Predictor model(o.model, o.seed);
  CheckpointInfo info;
  info.train_set = trained_on;
  info.train_checksum = ChecksumFiles(train_files);
  info.command = o.command;
  info.world_size = ranks ? ranks->size() : 1;
  std::vector<std::string> data_files = train_files;
  for (const std::string& f : ListSceneFiles(val_dir)) data_files.push_back(f);
  // Paths relative to the data root, as the user named it: the SHA-256 identifies a file, not one machine's folders.
  info.provenance = ToJson(own_layout ? CurrentProvenance(o.command, data_files)
                                      : CurrentProvenance(o.command, data_files, o.data_root, o.data_root_shown));
  int start_epoch = 1;
  double best_ade = std::numeric_limits<double>::infinity();
  if (writer) RemoveStaleTemporaries(o.out_dir);
  // The log says what made it first ("# provenance: " and one JSON object, model/provenance.h), then
  // the CSV; each resumption adds what made the rest.
  std::string log = "# provenance: " + info.provenance + "\n" + TrainLogHeader();
  if (o.resume && fs::exists(last_path)) {
    model = Predictor::Load(last_path);
    CheckUser(model.Info().train_set == trained_on,
              last_path + ": trained on " + model.Info().train_set + ", not " + trained_on);
    start_epoch = model.Info().epoch + 1;
    // Another rank count sums every step in another order: the resumed run would not be the run it
    // would have been (docs/DISTRIBUTED.md), so it is refused rather than silently different.
    const int trained_by = model.Info().world_size, now = ranks ? ranks->size() : 1;
    CheckUser(trained_by == now, last_path + ": trained by " + RankCount(trained_by) + ", resumed with " + RankCount(now) +
                                     "; resume with the same rank count (" +
                                     (trained_by == 1 ? std::string("no --nproc") : "--nproc " + std::to_string(trained_by)) +
                                     ") or start a new run");
    if (fs::exists(best_path)) {
      const CheckpointInfo best = Predictor::Load(best_path).Info();
      // A best.pt newer than last.pt comes from the epoch the kill interrupted: replayed
      // exactly, that epoch beats the best before it again, so only an older best.pt sets the bar.
      if (best.epoch < start_epoch) best_ade = best.val_ade;
    }
    info.command = model.Info().command;
    log = LogUpTo(log_path, start_epoch - 1);
    const size_t header = log.find(TrainLogHeader());
    log.insert(header, "# resumed after epoch " + std::to_string(start_epoch - 1) + ": " + info.provenance + "\n");
  }
  // Every epoch's files: best.pt, the optimizer's state, the log, and last.pt last, each
  // written whole and renamed; last.pt's epoch is the last complete one (docs/RELIABILITY.md).
  auto& net = ImplOf(model).net;
  torch::optim::RMSprop optimizer(net->parameters(), torch::optim::RMSpropOptions(o.lr));
  if (o.resume && start_epoch > 1) {
    const std::string opt = OptimizerPath(o.out_dir, start_epoch - 1);
    if (fs::exists(opt)) torch::load(optimizer, opt);
    else if (fs::exists(old_opt_path)) torch::load(optimizer, old_opt_path);  // runs from before per-epoch states
  }
  if (ranks)
    ranks->CheckSameEverywhere(
        RunFingerprint(o, trained_on, info.train_checksum, train.size(), val.size(), start_epoch, model.WeightsDigest()));

  EpochReport report;
  std::vector<size_t> order(train.size());
  for (int epoch = start_epoch; epoch <= o.epochs; ++epoch) {
    const auto t0 = std::chrono::steady_clock::now();
    for (auto& group : optimizer.param_groups())
      static_cast<torch::optim::RMSpropOptions&>(group.options()).lr(LearningRateAt(o, epoch));
    net->train();
    std::iota(order.begin(), order.end(), 0);
    std::mt19937_64 rng(o.seed * 1000003ull + epoch);  // per-epoch stream: resume replays it exactly
    std::shuffle(order.begin(), order.end(), rng);
    const double free_share = o.free_run_max * std::min(1.0, (epoch - 1.0) / o.free_run_warmup);
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    double sum_mdn = 0, sum_social = 0, sum_norm = 0, sum_rollout = 0, sum_nce = 0;
    int batches = 0;
    for (size_t i = 0; i < order.size(); i += o.batch) {
      std::vector<const Window*> chunk;
      internal::BatchDraws draws;
      for (size_t j = i; j < std::min(order.size(), i + o.batch); ++j) {
        chunk.push_back(&train[order[j]]);
        draws.noise_seed.push_back(WindowNoiseSeed(o.seed, epoch, j));
      }
      if (o.rotate) {
        std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
        draws.radians.resize(chunk.size());
        for (double& r : draws.radians) r = angle(rng);
      }
      draws.free_run = coin(rng) < free_share;
      const internal::LossWeights weights{BetaAt(o, epoch), AnchorAt(o, epoch), o.rollout, o.model.social_nce};
      const internal::StepResult step = internal::TrainStep(net, optimizer, chunk, draws, weights, o.clip, ranks.get(),
                                                            o.stop_requested && o.stop_requested());
      CheckUser(!step.stopped, "train: interrupted in epoch " + std::to_string(epoch) + "; " + last_path + " holds epoch " +
                                   std::to_string(epoch - 1) + " (continue with --resume)");
      sum_norm += step.grad_norm;
      sum_mdn += step.mdn;
      sum_social += step.social;
      sum_rollout += step.rollout;
      sum_nce += step.nce;
      ++batches;
    }
    net->eval();
    const Metrics m = ranks ? ValidateOverRanks(model, val, o.val_k, o.val_seed, *ranks)
                            : Evaluate(model, val, o.val_k, o.val_seed);
    if (!writer) continue;  // the other ranks go on to the next epoch's first step and wait there
    report = EpochReport{};
    report.epoch = epoch;
    report.mdn = sum_mdn / batches;
    report.social = sum_social / batches;
    report.grad_norm = sum_norm / batches;
    report.val_ade = m.ade_ped;
    report.val_fde = m.fde_ped;
    report.val_single_ade = m.ade_k1;
    report.val_single_fde = m.fde_k1;
    report.rollout = sum_rollout / batches;
    report.nce = sum_nce / batches;
    report.selection = SelectionScore(o.select_by, m.ade_ped, m.ade_k1);
    report.best = report.selection < best_ade;
    info.epoch = epoch;
    info.val_ade = report.selection;
    model.SetInfo(info);
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    report.eta_s = report.seconds * (o.epochs - epoch);
    if (report.best) {
      best_ade = report.selection;
      model.Save(best_path);
    }
    const std::string opt_path = OptimizerPath(o.out_dir, epoch);
    WriteFileAtomically(opt_path, SerializedOptimizer(optimizer, opt_path));
    log += LogLine(report);
    WriteFileAtomically(log_path, log);
    model.Save(last_path);  // the commit point of the epoch
    std::error_code ec;
    fs::remove(OptimizerPath(o.out_dir, epoch - 1), ec);
    fs::remove(old_opt_path, ec);
    if (on_epoch) on_epoch(report);
  }
  return report;
}

}  // namespace modescope
