#include "model/internal/train_step.h"

#include "model/distributed/ranks.h"
#include "model/internal/batch.h"
#include "model/internal/coding_rate.h"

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
                     const BatchDraws& draws, double beta, double clip) {
  Batch b = BatchOf(windows, draws, 0, windows.size());
  auto gen = MakeGenerator(0);  // unused: the batch's windows carry their noise streams
  auto out = net->ForwardTeacher(b, gen, draws.free_run);
  // Step 9: L_all = L_mdn + beta * L_social.
  auto loss = out.mdn + beta * out.social;
  optimizer.zero_grad();
  loss.backward();
  StepResult r;
  r.grad_norm = torch::nn::utils::clip_grad_norm_(net->parameters(), clip);
  optimizer.step();
  r.mdn = out.mdn.item<double>();
  r.social = out.social.item<double>();
  return r;
}

// L_social of the batch over ranks. The rows of step t are gathered from every rank
// (rank 0's first, as one process lays out its windows) by summing a buffer each
// rank writes its own rows into; the included steps (>= 2 rows) go round the ranks,
// each rank taking the coding rates of its turns. Returns this rank's part of the
// loss, and in `row_grad` the gradient of the whole loss for this rank's rows.
double SocialOverRanks(const ModelOptions& o, const TeacherOutput& out, size_t steps, Ranks& ranks,
                       torch::Tensor& local_rows, torch::Tensor& row_grad) {
  const int w = ranks.size(), me = ranks.rank();
  const int64_t width = o.mode_dim + o.modes;
  auto counts = torch::zeros({w, static_cast<int64_t>(steps)}, torch::kDouble);
  std::vector<torch::Tensor> mine(steps);
  for (size_t t = 0; t < steps; ++t) {
    mine[t] = t < out.step_slices.size() ? torch::cat({out.step_slices[t], out.step_modes[t]}, 1)
                                         : torch::empty({0, width});
    counts[me][t] = static_cast<double>(mine[t].size(0));
  }
  ranks.SumInPlace(counts);
  auto per_step = counts.sum(0);
  std::vector<int64_t> rows(steps), first_row(steps), my_first(steps);
  int64_t total = 0, included = 0;
  for (size_t t = 0; t < steps; ++t) {
    rows[t] = static_cast<int64_t>(per_step[t].item<double>());
    first_row[t] = total;
    my_first[t] = total + static_cast<int64_t>(counts.narrow(0, 0, me).select(1, t).sum().item<double>());
    total += rows[t];
    included += rows[t] >= 2;
  }
  auto gathered = torch::zeros({total, width});
  for (size_t t = 0; t < steps; ++t)
    if (mine[t].size(0) > 0) gathered.narrow(0, my_first[t], mine[t].size(0)).copy_(mine[t].detach());
  ranks.SumInPlace(gathered);
  gathered.requires_grad_(true);

  std::vector<torch::Tensor> slices, modes;
  std::vector<int64_t> my_rows;
  int64_t turn = 0;
  for (size_t t = 0; t < steps; ++t) {
    if (rows[t] < 2) continue;
    if (turn++ % w != me) continue;
    auto step_rows = gathered.narrow(0, first_row[t], rows[t]);
    slices.push_back(step_rows.narrow(1, 0, o.mode_dim));
    modes.push_back(step_rows.narrow(1, o.mode_dim, o.modes));
    my_rows.push_back(rows[t]);
  }
  double part = 0;
  torch::Tensor grad = torch::zeros_like(gathered);
  if (!my_rows.empty()) {
    auto values = RateReductionOfSlices(torch::cat(slices, 0), torch::cat(modes, 0), my_rows, o.eps2);
    auto loss = -o.lambda * values.sum() / static_cast<double>(included);
    grad = torch::autograd::grad({loss}, {gathered})[0];
    part = loss.item<double>();
  }
  ranks.SumInPlace(grad);
  std::vector<torch::Tensor> own_rows, own_grad;
  for (size_t t = 0; t < steps; ++t) {
    if (mine[t].size(0) == 0) continue;
    own_rows.push_back(mine[t]);
    own_grad.push_back(grad.narrow(0, my_first[t], mine[t].size(0)));
  }
  if (!own_rows.empty()) {
    local_rows = torch::cat(own_rows, 0);
    row_grad = torch::cat(own_grad, 0);
  }
  return part;
}

StepResult StepOverRanks(ModeNetwork& net, torch::optim::Optimizer& optimizer,
                         const std::vector<const Window*>& windows, const BatchDraws& draws, double beta, double clip,
                         Ranks& ranks, bool stop_requested) {
  const ModelOptions& o = net->options();
  const size_t n = windows.size(), w = ranks.size(), me = ranks.rank();
  const size_t lo = n * me / w, hi = n * (me + 1) / w;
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
    social_part = SocialOverRanks(o, out, static_cast<size_t>(o.window.pred_steps), ranks, local_rows, row_grad);

  optimizer.zero_grad();
  if (out.mdn.defined()) {
    // The MDN term and, through the rows' gradient, this rank's share of beta * L_social.
    auto loss = out.mdn;
    if (local_rows.defined()) loss = loss + beta * (local_rows * row_grad).sum();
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
                     const BatchDraws& draws, double beta, double clip, Ranks* ranks, bool stop_requested) {
  if (ranks && ranks->size() > 1) return StepOverRanks(net, optimizer, windows, draws, beta, clip, *ranks, stop_requested);
  StepResult r;
  if (stop_requested) {
    r.stopped = true;
    return r;
  }
  return StepAlone(net, optimizer, windows, draws, beta, clip);
}

}  // namespace modescope::internal
