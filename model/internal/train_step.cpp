#include "model/internal/train_step.h"

#include "model/distributed/ranks.h"
#include "model/internal/batch.h"
#include "model/internal/social_over_ranks.h"

namespace modescope::internal {

namespace {

Batch BatchOf(const std::vector<const Window*>& windows, const BatchDraws& draws, size_t lo, size_t hi) {
  Batch b = MakeBatch(std::vector<const Window*>(windows.begin() + lo, windows.begin() + hi));
  if (!draws.radians.empty())
    RotateWindows(b, std::vector<double>(draws.radians.begin() + lo, draws.radians.begin() + hi));
  b.window_noise_seed.assign(draws.noise_seed.begin() + lo, draws.noise_seed.begin() + hi);
  return b;
}

StepResult StepAlone(ModeNetwork& net, torch::optim::Optimizer& optimizer, const std::vector<const Window*>& windows,
                     const BatchDraws& draws, const LossWeights& w, double clip) {
  Batch b = BatchOf(windows, draws, 0, windows.size());
  auto gen = MakeGenerator(0);  // unused: the batch's windows carry their noise streams
  auto out = net->ForwardTeacher(b, gen, draws.free_run, nullptr, w.rollout > 0);
  // Step 9: L_all = L_mdn + beta * L_social.
  auto loss = out.mdn + w.beta * out.social;
  if (out.anchor.defined()) loss = loss + w.anchor * out.anchor;
  if (out.rollout.defined()) loss = loss + w.rollout * out.rollout;
  if (out.nce.defined()) loss = loss + w.nce * out.nce;
  if (out.null_prior.defined()) loss = loss + out.null_prior;  // weighted already (null_prior_weight)
  optimizer.zero_grad();
  loss.backward();
  StepResult r;
  r.grad_norm = torch::nn::utils::clip_grad_norm_(net->parameters(), clip);
  optimizer.step();
  r.mdn = out.mdn.item<double>();
  r.social = out.social.item<double>();
  if (out.rollout.defined()) r.rollout = out.rollout.item<double>();
  if (out.nce.defined()) r.nce = out.nce.item<double>();
  return r;
}

// Rank `me`'s windows [lo, hi) of the batch: consecutive, so that the ranks' rows line
// up as one process's, and cut where each rank's share of the work is about equal
// (agents for the recurrence plus candidate pairs for the edges).
std::pair<size_t, size_t> ShareOf(const std::vector<const Window*>& windows, int w, int me) {
  std::vector<double> cum{0};
  for (const Window* win : windows) {
    const double a = win->NumAgents();
    cum.push_back(cum.back() + a + a * (a - 1) / 4);
  }
  auto cut = [&](int r) {
    if (r == 0) return size_t{0};
    if (r == w) return windows.size();
    const double target = cum.back() * r / w;
    size_t i = 0;
    while (i < windows.size() && cum[i + 1] <= target) ++i;
    // The cut nearer the target, of the two around it.
    if (i < windows.size() && cum[i + 1] - target < target - cum[i]) ++i;
    return i;
  };
  return {cut(me), std::max(cut(me), cut(me + 1))};
}

StepResult StepOverRanks(ModeNetwork& net, torch::optim::Optimizer& optimizer,
                         const std::vector<const Window*>& windows, const BatchDraws& draws, const LossWeights& w,
                         double clip, Ranks& ranks, bool stop_requested) {
  const ModelOptions& o = net->options();
  const auto [lo, hi] = ShareOf(windows, ranks.size(), ranks.rank());
  BatchShare share;
  for (const Window* win : windows) share.batch_agents += win->NumAgents();

  // L_social over ranks (social_over_ranks.h): started as soon as this rank's rows exist, so that
  // the Gram sums travel while the recurrence runs; no edge row of a large step leaves its rank.
  SocialOverRanks social_term(o, ranks);
  if (o.UsesSocialLoss()) share.rows_ready = [&](const TeacherOutput& done) { social_term.Start(done); };
  TeacherOutput out;
  if (hi > lo) {
    Batch b = BatchOf(windows, draws, lo, hi);
    auto gen = MakeGenerator(0);  // unused: the windows carry their noise streams
    out = net->ForwardTeacher(b, gen, draws.free_run, &share, w.rollout > 0);
  }
  torch::Tensor social;
  if (o.UsesSocialLoss()) social = social_term.Finish(out);
  // Every rank has the whole term's value; rank 0's goes into the sum below.
  const double social_part = social.defined() && ranks.rank() == 0 ? social.item<double>() : 0.0;

  optimizer.zero_grad();
  if (out.mdn.defined()) {
    // The MDN term and this rank's rows' share of beta * L_social's gradient.
    auto loss = out.mdn;
    // Like the MDN term, the anchor, rollout and contrastive terms are shares of the batch's.
    if (out.anchor.defined()) loss = loss + w.anchor * out.anchor;
    if (out.rollout.defined()) loss = loss + w.rollout * out.rollout;
    if (out.nce.defined()) loss = loss + w.nce * out.nce;
    if (out.null_prior.defined()) loss = loss + out.null_prior;
    if (social.defined() && social.requires_grad()) loss = loss + w.beta * social;
    loss.backward();
  }
  // The parameters' gradients, the losses and the stop flag, summed over ranks in one collective.
  std::vector<torch::Tensor> params = net->parameters(), flat;
  for (auto& p : params) flat.push_back(p.grad().defined() ? p.grad().reshape(-1) : torch::zeros({p.numel()}));
  flat.push_back(torch::tensor({out.mdn.defined() ? out.mdn.item<float>() : 0.f, static_cast<float>(social_part),
                                out.rollout.defined() ? out.rollout.item<float>() : 0.f,
                                out.nce.defined() ? out.nce.item<float>() : 0.f, stop_requested ? 1.f : 0.f}));
  auto sum = torch::cat(flat);
  ranks.SumInPlace(sum);
  const int64_t k = sum.size(0);
  StepResult r;
  r.mdn = sum[k - 5].item<double>();
  r.social = sum[k - 4].item<double>();
  r.rollout = sum[k - 3].item<double>();
  r.nce = sum[k - 2].item<double>();
  r.stopped = sum[k - 1].item<double>() > 0;
  if (r.stopped) return r;
  int64_t at = 0;
  for (auto& p : params) {
    auto g = sum.narrow(0, at, p.numel()).view_as(p);
    if (p.grad().defined()) p.mutable_grad().copy_(g);
    else p.mutable_grad() = g.clone();
    at += p.numel();
  }
  r.grad_norm = torch::nn::utils::clip_grad_norm_(params, clip);
  optimizer.step();
  return r;
}

}  // namespace

StepResult TrainStep(ModeNetwork& net, torch::optim::Optimizer& optimizer, const std::vector<const Window*>& windows,
                     const BatchDraws& draws, const LossWeights& weights, double clip, Ranks* ranks,
                     bool stop_requested) {
  if (ranks && ranks->size() > 1)
    return StepOverRanks(net, optimizer, windows, draws, weights, clip, *ranks, stop_requested);
  StepResult r;
  if (stop_requested) {
    r.stopped = true;
    return r;
  }
  return StepAlone(net, optimizer, windows, draws, weights, clip);
}

}  // namespace modescope::internal
