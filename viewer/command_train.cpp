#include <cstdio>
#include <cstring>
#include <cxxopts.hpp>
#include <iostream>

#include "analysis/reference_partition.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "model/distributed/launch.h"
#include "model/predictor.h"
#include "model/trainer.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/interrupt.h"
#include "viewer/model_flags.h"

namespace modescope {

namespace {

void AddTrainFlags(cxxopts::Options& opts, TrainOptions& o, int& nproc) {
  opts.add_options()
      ("set", "eth, hotel, univ, zara1 or zara2 (trains on SET/train, selects on SET/val)", cxxopts::value(o.set)->default_value("zara1"))
      ("data-root", "folder holding the sets", cxxopts::value(o.data_root))
      ("train", "instead of --set: a folder (or file) of training scenes, any layout (with --val)", cxxopts::value(o.train_dir))
      ("val", "the folder (or file) of validation scenes the best epoch is chosen on", cxxopts::value(o.val_dir))
      ("out", "run folder (last.pt, best.pt, optimizer.pt, train.log)", cxxopts::value(o.out_dir))
      ("epochs", "epochs", cxxopts::value(o.epochs)->default_value("200"))
      ("seed", "seed of every random draw", cxxopts::value(o.seed)->default_value("1"))
      ("batch", "windows per step", cxxopts::value(o.batch)->default_value("8"))
      ("lr", "RMSprop learning rate", cxxopts::value(o.lr)->default_value("0.001"))
      ("lr-schedule", "constant, or cosine: anneal from --lr towards 0 over --epochs",
       cxxopts::value<std::string>()->default_value("constant"))
      ("clip", "gradient-norm clip", cxxopts::value(o.clip)->default_value("10"))
      ("val-k", "samples for the validation ADE", cxxopts::value(o.val_k)->default_value("20"))
      ("max-windows", "use only the first N train and val windows (0: all)", cxxopts::value(o.max_windows)->default_value("0"))
      ("free-run", "largest share of batches trained on their own rollouts (scheduled sampling)",
       cxxopts::value(o.free_run_max)->default_value("0"))
      ("free-run-warmup", "epochs over which that share ramps up from 0", cxxopts::value(o.free_run_warmup)->default_value("10"))
      ("rotate", "augment: turn each training window by a random angle about the origin")
      ("late-beta", "the weight of L_social from epoch --late-beta-from on, instead of --beta",
       cxxopts::value(o.late_beta)->default_value("0"))
      ("late-beta-from", "the first epoch trained with --late-beta (0: --beta throughout)",
       cxxopts::value(o.late_beta_from)->default_value("0"))
      ("anchor", "weight of the anchor term: the cross-entropy of the modes against the reference partition "
       "(k-means on the training split's edge descriptors, docs/MODES.md)", cxxopts::value<double>()->default_value("0"))
      ("anchor-epochs", "the anchor term weighs in the first N epochs only (0: throughout)",
       cxxopts::value(o.anchor_epochs)->default_value("0"))
      ("rollout", "weight of the rollout term: the mean distance (m) of the single forecast, fed back with its "
       "gradient, to the true positions (docs/MODEL.md; 0: none)", cxxopts::value(o.rollout)->default_value("0"))
      ("null-mode", "one mode adds exactly nothing to the agent's social state (reported mode 1; docs/MODEL.md)")
      ("null-prior", "with --null-mode: the prior probability of the null mode (the others share the rest); training "
       "adds each edge's KL(p(G | E) || prior), after NRI's sparsity prior (0: none)", cxxopts::value<double>()->default_value("0"))
      ("null-prior-weight", "the null prior's weight in L_all (1: NRI's; its KL counts at every step of every edge)",
       cxxopts::value<double>()->default_value("1"))
      ("social-nce", "weight of the contrastive social term after Social-NCE: the forecast pulled to the truth and "
       "pushed out of the other agents' future zones (docs/MODEL.md; 0: none)", cxxopts::value<double>()->default_value("0"))
      ("nce-temperature", "its temperature, a length (m): similarity is -distance / temperature",
       cxxopts::value<double>()->default_value("0.1"))
      ("nce-horizon", "its predicted steps, 1 to 12", cxxopts::value<int>()->default_value("4"))
      ("nce-radius", "the distance (m) of its negatives from each other agent's future position",
       cxxopts::value<double>()->default_value("0.2"))
      ("nce-noise", "the spread (m) of the Gaussian noise on its keys", cxxopts::value<double>()->default_value("0.1"))
      ("select-by", "what picks best.pt on val: best-of-k (ADE of --val-k samples), single (the single forecast's "
       "ADE) or mix (their mean)", cxxopts::value<std::string>()->default_value("best-of-k"))
      ("reference-seed", "the k-means seed of the reference partition (default: --seed)", cxxopts::value<uint64_t>())
      ("reference-frame", "the reference partition's descriptors: world ([dp, dv]) or agent (distance, bearing, "
       "relative heading, closing speed; docs/MODES.md)", cxxopts::value<std::string>()->default_value("world"))
      ("resume", "continue the run in --out where it stopped")
      ("h,help", "show this help");
  opts.add_options("Data-parallel training (docs/DISTRIBUTED.md; Gloo has no authentication: trusted networks only)")
      ("nproc", "train with N local processes (ranks), each taking its share of every batch",
       cxxopts::value(nproc)->default_value("1"))
      ("world-size", "ranks of a run across machines (start one per machine with the same options)",
       cxxopts::value(o.ranks.world_size)->default_value("1"))
      ("rank", "this process's rank, 0 to world-size - 1; rank 0 validates and writes --out",
       cxxopts::value(o.ranks.rank)->default_value("0"))
      ("master", "HOST:PORT where rank 0's store listens and the others meet it", cxxopts::value(o.ranks.master))
      ("bind", "the address this rank's connections use (default: rank 0 the --master host, the others their hostname's)",
       cxxopts::value(o.ranks.bind))
      ("store-file", "set by --nproc for its ranks", cxxopts::value(o.ranks.store_file));
  AddModelFlags(opts, o.model);
}

// The flags cxxopts cannot bind directly, checked; the reference partition fitted when anchoring.
void ApplyTrainFlags(const cxxopts::ParseResult& args, TrainOptions& o) {
  CheckUser(o.train_dir.empty() || args.count("set") == 0, "--set and --train: give one (a shipped set or your own split)");
  ApplyModelFlags(args, o.model);
  o.model.anchor = args["anchor"].as<double>();
  o.model.null_mode = args.count("null-mode") > 0;
  o.model.null_prior = args["null-prior"].as<double>();
  o.model.null_prior_weight = args["null-prior-weight"].as<double>();
  CheckUser(o.model.null_prior > 0 || args.count("null-prior-weight") == 0, "--null-prior-weight: needs --null-prior P");
  o.model.social_nce = args["social-nce"].as<double>();
  for (const char* flag : {"nce-temperature", "nce-horizon", "nce-radius", "nce-noise"})
    CheckUser(o.model.social_nce > 0 || args.count(flag) == 0, std::string("--") + flag + ": needs --social-nce WEIGHT");
  o.model.nce_temperature = args["nce-temperature"].as<double>();
  o.model.nce_horizon = args["nce-horizon"].as<int>();
  o.model.nce_radius = args["nce-radius"].as<double>();
  o.model.nce_noise = args["nce-noise"].as<double>();
  CheckUser(o.model.anchor >= 0, "--anchor: expected a non-negative weight");
  CheckUser(o.model.anchor > 0 || args.count("reference-seed") == 0, "--reference-seed: needs --anchor WEIGHT");
  CheckUser(o.model.anchor > 0 || args.count("reference-frame") == 0, "--reference-frame: needs --anchor WEIGHT");
  const ReferenceFrame frame = ParseReferenceFrame(args["reference-frame"].as<std::string>(), "--reference-frame");
  if (o.model.anchor > 0) {
    // Fitted on the training split with the model's own neighbourhood, the same on every rank and on resume.
    const std::string train = o.train_dir.empty() ? o.data_root + "/" + o.set + "/train" : o.train_dir;
    const Neighborhood& rule = o.model.neighborhood;
    const uint64_t seed = args.count("reference-seed") ? args["reference-seed"].as<uint64_t>() : o.seed;
    o.model.reference = FitReferencePartition(EdgeDescriptors(LoadScenes(train), rule, frame), o.model.modes, seed, frame);
  }
  o.rotate = args.count("rotate") > 0;
  const std::string schedule = args["lr-schedule"].as<std::string>();
  CheckUser(schedule == "constant" || schedule == "cosine",
            "--lr-schedule: expected constant or cosine, got '" + schedule + "'");
  o.lr_schedule = schedule == "cosine" ? TrainOptions::LrSchedule::kCosine : TrainOptions::LrSchedule::kConstant;
  o.resume = args.count("resume") > 0;
  o.data_root_shown = args.count("data-root") ? o.data_root : "the shipped ETH/UCY data (data/eth_ucy of the assets)";
  o.select_by = ParseSelectBy(args["select-by"].as<std::string>());
}

void PrintEpoch(const EpochReport& r) {  // rank 0's epochs only
  char rollout[64] = "";
  if (r.rollout > 0) std::snprintf(rollout, sizeof rollout, "  rollout %.3f", r.rollout);
  if (r.nce > 0) std::snprintf(rollout + std::strlen(rollout), sizeof rollout - std::strlen(rollout), "  nce %.3f", r.nce);
  std::fprintf(stderr,
               "epoch %4d  mdn %8.4f  social %8.4f%s  |grad| %7.2f  val ADE %.3f FDE %.3f  single %.3f/%.3f  %5.1fs  ETA "
               "%s%s\n",
               r.epoch, r.mdn, r.social, rollout, r.grad_norm, r.val_ade, r.val_fde, r.val_single_ade, r.val_single_fde,
               r.seconds, FormatDuration(r.eta_s).c_str(), r.best ? "  *best" : "");
}

}  // namespace

int RunTrain(int argc, char** argv) {
  cxxopts::Options opts("modescope train", "Train the interaction-mode model on a leave-one-out ETH/UCY set.");
  TrainOptions o;
  o.data_root = AssetsDir() + "/data/eth_ucy";
  int nproc = 1;
  AddTrainFlags(opts, o, nproc);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope train --set zara1 --epochs 40 --out runs/zara1-v1   (the paper's recipe)",
                     "modescope train --set zara1 --epochs 40 --seed 3 --rotate --offset-base cv --rollout 1 --select-by single "
                     "--out runs/zara1-v1   (the shipped recipe; then calibrate and order-modes)",
                     "modescope train --train my-data/train --val my-data/val --epochs 40 --out runs/mine",
                     "modescope train --set zara1 --epochs 40 --nproc 2 --out runs/zara1-2p",
                     "modescope train ... --world-size 2 --rank 0 --master 10.0.0.1:29500   (on 10.0.0.1)",
                     "modescope train ... --world-size 2 --rank 1 --master 10.0.0.1:29500   (on the other machine)"}))
    return 0;
  ApplyTrainFlags(args, o);
  const bool launched_rank = !o.ranks.store_file.empty();
  CheckUser(nproc >= 1, "--nproc: expected at least 1, got " + std::to_string(nproc));
  CheckUser(nproc == 1 || args.count("world-size") == 0, "--nproc and --world-size: give one (local ranks, or a run across machines)");
  if (nproc > 1 && !launched_rank) {
    o.Check();  // a mistake is one line here, not one per rank
    return LaunchLocalRanks(std::vector<std::string>(argv, argv + argc), nproc);
  }
  if (launched_rank) o.ranks.world_size = nproc;
  // The user's command, without the --rank and --store-file the launcher adds at the end.
  std::string command = "modescope";
  for (int i = 0; i < (launched_rank ? argc - 4 : argc); ++i) command += std::string(" ") + argv[i];
  o.command = command;
  SetComputeThreads(1);
  CatchInterrupts();
  o.stop_requested = Interrupted;
  Train(o, PrintEpoch);
  return 0;
}

}  // namespace modescope
