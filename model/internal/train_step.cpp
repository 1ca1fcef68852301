#include "model/internal/train_step.h"

#include "model/distributed/ranks.h"
#include "model/internal/batch.h"
#include "model/internal/coding_rate.h"
#include "model/internal/social_term.h"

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
                     const BatchDraws& draws, double beta, double anchor, double clip) {
  Batch b = BatchOf(windows, draws, 0, windows.size());
  auto gen = MakeGenerator(0);  // unused: the batch's windows carry their noise streams
  auto out = net->ForwardTeacher(b, gen, draws.free_run);
  // Step 9: L_all = L_mdn + beta * L_social.
  auto loss = out.mdn + beta * out.social;
  if (out.anchor.defined()) loss = loss + anchor * out.anchor;
  optimizer.zero_grad();
  loss.backward();
  StepResult r;
  r.grad_norm = torch::nn::utils::clip_grad_norm_(net->parameters(), clip);
  optimizer.step();
  r.mdn = out.mdn.item<double>();
  r.social = out.social.item<double>();
  return r;
}

// L_social of the batch over ranks. The steps with two rows or more are dealt out
// to the ranks, each to the one with the fewest rows so far; every rank sends each
// step's rows to the step's owner, which lays them out as one process would (rank
// 0's rows first) and takes the step's coding rates. The rates' gradients travel
// back the same way. Returns this rank's part of the loss and, in row_grad, the
// gradient of the whole loss for this rank's rows (local_rows).
double SocialOverRanks(const ModelOptions& o, const TeacherOutput& out, int64_t steps, Ranks& ranks,
                       torch::Tensor& local_rows, torch::Tensor& row_grad) {
  const int w = ranks.size(), me = ranks.rank();
  const int64_t width = o.mode_dim + o.modes;
  std::vector<torch::Tensor> mine(steps);
  auto counts = torch::zeros({w, steps}, torch::kLong);
  for (int64_t t = 0; t < steps; ++t) {
    mine[t] = t < static_cast<int64_t>(out.step_slices.size()) ? torch::cat({out.step_slices[t], out.step_modes[t]}, 1)
                                                               : torch::empty({0, width});
    counts[me][t] = mine[t].size(0);
  }
  ranks.SumInPlace(counts);  // every rank's rows per step, known everywhere
  std::vector<std::vector<int64_t>> n(w, std::vector<int64_t>(steps));
  std::vector<int64_t> rows(steps, 0), owner(steps, -1), load(w, 0);
  int64_t included = 0;
  for (int64_t t = 0; t < steps; ++t) {
    for (int q = 0; q < w; ++q) rows[t] += n[q][t] = counts[q][t].item<int64_t>();
    if (rows[t] < 2) continue;
    ++included;
    owner[t] = std::min_element(load.begin(), load.end()) - load.begin();
    load[owner[t]] += rows[t];
  }
  if (included == 0) return 0.0;

  // Sent to rank r: this rank's rows of r's steps, in step order.
  std::vector<torch::Tensor> send;
  std::vector<int64_t> send_rows(w, 0), recv_rows(w, 0);
  for (int r = 0; r < w; ++r)
    for (int64_t t = 0; t < steps; ++t)
      if (owner[t] == r) {
        send.push_back(mine[t]);
        send_rows[r] += n[me][t];
      }
  for (int q = 0; q < w; ++q)
    for (int64_t t = 0; t < steps; ++t)
      if (owner[t] == me) recv_rows[q] += n[q][t];
  auto sent = torch::cat(send, 0);
  auto received = ranks.Exchange(sent.detach(), send_rows, recv_rows).requires_grad_(true);

  // This rank's steps, each with every rank's rows in rank order.
  std::vector<torch::Tensor> step_rows;
  std::vector<int64_t> my_rows, from(w, 0);
  for (int q = 1; q < w; ++q) from[q] = from[q - 1] + recv_rows[q - 1];
  for (int64_t t = 0; t < steps; ++t) {
    if (owner[t] != me) continue;
    for (int q = 0; q < w; ++q) {
      if (n[q][t] > 0) step_rows.push_back(received.narrow(0, from[q], n[q][t]));
      from[q] += n[q][t];
    }
    my_rows.push_back(rows[t]);
  }
  double part = 0;
  auto grad = torch::zeros_like(received);
  if (!my_rows.empty()) {
    auto all = torch::cat(step_rows, 0);
    auto values = SocialTermOverSteps(all.narrow(1, 0, o.mode_dim), all.narrow(1, o.mode_dim, o.modes), my_rows, o);
    auto loss = values.sum() / static_cast<double>(included);
    grad = torch::autograd::grad({loss}, {received})[0];
    part = loss.item<double>();
  }
  row_grad = ranks.Exchange(grad, recv_rows, send_rows);  // back to the rows' ranks, in the order they were sent
  local_rows = sent;
  return part;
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
                         const std::vector<const Window*>& windows, const BatchDraws& draws, double beta,
                         double anchor, double clip, Ranks& ranks, bool stop_requested) {
  const ModelOptions& o = net->options();
  const auto [lo, hi] = ShareOf(windows, ranks.size(), ranks.rank());
  BatchShare share;
  for (const Window* win : windows) share.batch_agents += win->NumAgents();

  TeacherOutput out;
  if (hi > lo) {
    Batch b = BatchOf(windows, draws, lo, hi);
    auto gen = MakeGenerator(0);  // unused: the windows carry their noise streams
    out = net->ForwardTeacher(b, gen, draws.free_run, &share);
  }
  double social_part = 0;
  torch::Tensor local_rows, row_grad;
  if (o.UsesSocialLoss())
    social_part = SocialOverRanks(o, out, o.window.pred_steps, ranks, local_rows, row_grad);

  optimizer.zero_grad();
  if (out.mdn.defined()) {
    // The MDN term and, through the rows' gradient, this rank's share of beta * L_social.
    auto loss = out.mdn;
    if (out.anchor.defined()) loss = loss + anchor * out.anchor;  // like the MDN term, a share of the batch's
    if (local_rows.defined() && local_rows.size(0) > 0) loss = loss + beta * (local_rows * row_grad).sum();
    loss.backward();
  }
  // The parameters' gradients, the losses and the stop flag, summed over ranks in one collective.
  std::vector<torch::Tensor> params = net->parameters(), flat;
  for (auto& p : params) flat.push_back(p.grad().defined() ? p.grad().reshape(-1) : torch::zeros({p.numel()}));
  flat.push_back(torch::tensor({out.mdn.defined() ? out.mdn.item<float>() : 0.f, static_cast<float>(social_part),
                                stop_requested ? 1.f : 0.f}));
  auto sum = torch::cat(flat);
  ranks.SumInPlace(sum);
  const int64_t k = sum.size(0);
  StepResult r;
  r.mdn = sum[k - 3].item<double>();
  r.social = sum[k - 2].item<double>();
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
                     const BatchDraws& draws, double beta, double anchor, double clip, Ranks* ranks,
                     bool stop_requested) {
  if (ranks && ranks->size() > 1)
    return StepOverRanks(net, optimizer, windows, draws, beta, anchor, clip, *ranks, stop_requested);
  StepResult r;
  if (stop_requested) {
    r.stopped = true;
    return r;
  }
  return StepAlone(net, optimizer, windows, draws, beta, anchor, clip);
}

}  // namespace modescope::internal
