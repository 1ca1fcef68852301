#include "model/internal/social_over_ranks.h"

#include <algorithm>
#include <cstdlib>

#include "model/distributed/ranks.h"
#include "model/internal/rate_reduction_over_ranks.h"
#include "model/internal/social_term.h"

namespace modescope::internal {

SocialOverRanks::StepRows SocialOverRanks::RowsOf(const TeacherOutput& out, const std::vector<bool>& keep) const {
  const int64_t steps = static_cast<int64_t>(keep.size());
  StepRows r;
  r.rows.assign(steps, 0);
  std::vector<torch::Tensor> slices, modes;
  for (int64_t t = 0; t < steps && t < static_cast<int64_t>(out.step_slices.size()); ++t) {
    if (!keep[t]) continue;
    slices.push_back(out.step_slices[t]);
    modes.push_back(out.step_modes[t]);
    r.rows[t] = out.step_slices[t].size(0);
  }
  r.z = slices.empty() ? torch::empty({0, o_.mode_dim}) : torch::cat(slices, 0);
  r.pi = modes.empty() ? torch::empty({0, o_.modes}) : torch::cat(modes, 0);
  return r;
}

void SocialOverRanks::Start(const TeacherOutput& out) {
  started_ = true;
  const int w = ranks_.size(), me = ranks_.rank();
  const int64_t steps = o_.window.pred_steps;
  // Every rank's rows per step, known everywhere: one small all-reduce.
  auto counts = torch::zeros({w, steps}, torch::kDouble);
  for (int64_t t = 0; t < steps && t < static_cast<int64_t>(out.step_slices.size()); ++t)
    counts[me][t] = static_cast<double>(out.step_slices[t].size(0));
  ranks_.SumInPlace(counts);
  auto c = counts.to(torch::kLong).contiguous();
  n_.assign(w, std::vector<int64_t>(steps));
  large_.assign(steps, false);
  small_.assign(steps, false);
  included_ = 0;
  bool any_large = false;
  // A test hook: every step by its sums, so that a small test batch takes the Gram path too.
  const bool sums_only = std::getenv("MODESCOPE_TEST_SUMS_FOR_EVERY_STEP") != nullptr;
  for (int64_t t = 0; t < steps; ++t) {
    int64_t total = 0;
    for (int q = 0; q < w; ++q) total += n_[q][t] = c.data_ptr<int64_t>()[q * steps + t];
    if (total < 2) continue;
    ++included_;
    (sums_only || total >= 2 * o_.mode_dim ? large_ : small_)[t] = true;
    any_large = any_large || large_[t];
  }
  big_ = RowsOf(out, large_);
  little_ = RowsOf(out, small_);
  if (!any_large) return;
  sums_ = RateSumsOfRows(big_.z, big_.pi, big_.rows, o_);
  finish_sum_ = ranks_.StartSum(sums_);
}

torch::Tensor SocialOverRanks::SmallSteps() {
  const int w = ranks_.size(), me = ranks_.rank();
  const int64_t steps = static_cast<int64_t>(small_.size()), width = o_.mode_dim + o_.modes;
  std::vector<int64_t> total(w, 0);
  for (int q = 0; q < w; ++q)
    for (int64_t t = 0; t < steps; ++t)
      if (small_[t]) total[q] += n_[q][t];
  // Gloo gathers equal shapes: every rank's rows of the small steps, padded to the longest.
  const int64_t longest = *std::max_element(total.begin(), total.end());
  auto send = torch::zeros({longest, width});
  if (total[me] > 0) send.narrow(0, 0, total[me]).copy_(torch::cat({little_.z, little_.pi}, 1).detach());
  const std::vector<torch::Tensor> got = ranks_.Gather(send);
  // Each small step's rows in rank order, as one process holds them; this rank's own rows live.
  std::vector<torch::Tensor> z, pi;
  std::vector<int64_t> rows, at(w, 0);
  for (int64_t t = 0; t < steps; ++t) {
    if (!small_[t]) continue;
    int64_t step_rows = 0;
    for (int q = 0; q < w; ++q) {
      const int64_t n = n_[q][t];
      if (n == 0) continue;
      if (q == me) {
        z.push_back(little_.z.narrow(0, at[q], n));
        pi.push_back(little_.pi.narrow(0, at[q], n));
      } else {
        z.push_back(got[q].narrow(0, at[q], n).narrow(1, 0, o_.mode_dim));
        pi.push_back(got[q].narrow(0, at[q], n).narrow(1, o_.mode_dim, o_.modes));
      }
      at[q] += n;
      step_rows += n;
    }
    rows.push_back(step_rows);
  }
  return SocialTermOverSteps(torch::cat(z, 0), torch::cat(pi, 0), rows, o_).sum();
}

torch::Tensor SocialOverRanks::Finish(const TeacherOutput& out) {
  if (!started_) Start(out);
  started_ = false;
  auto total = torch::zeros({});
  if (included_ == 0) return total;
  if (finish_sum_) {
    finish_sum_();
    finish_sum_ = nullptr;
    // Each rank factors its share of the steps' d x d matrices; every rank gets them all.
    const auto factors = ranks_.Gather(FactorsOfSums(sums_, o_.window.pred_steps, o_, ranks_.rank(), ranks_.size()));
    int64_t large = 0;
    auto mean = SocialTermFromSums(big_.z, big_.pi, big_.rows, sums_, factors, o_, &large);
    total = total + mean * static_cast<double>(large);
  }
  if (std::find(small_.begin(), small_.end(), true) != small_.end()) total = total + SmallSteps();
  return total / static_cast<double>(included_);
}

}  // namespace modescope::internal
