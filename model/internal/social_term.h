#pragma once
// Internal to model/: L_social of a batch's steps from the rows that enter it (docs/MODEL.md,
// "Social-term options"). One place for the term, so that one process and the owner of a
// step on many ranks (train_step.cpp) compute it alike.
#include <torch/torch.h>

#include <vector>

#include "model/model_options.h"

namespace modescope::internal {

// Per step t: -lambda (R(Z_t) - R_c(Z_t | Pi_t)) + balance * KL(mean_i pi_i || uniform), Z's rows
// L2-normalised (paper step 5). z [M, d] and pi [M, G] hold the steps' rows one step after the
// other, rows_per_step[t] (>= 1) of them. Returns [T]; the caller averages over the batch's steps.
torch::Tensor SocialTermOverSteps(const torch::Tensor& z, const torch::Tensor& pi,
                                  const std::vector<int64_t>& rows_per_step, const ModelOptions& o);

// balance's part alone: per step, KL(mean_i pi_i || uniform) = sum_m pbar_m log(G pbar_m).
torch::Tensor MembershipImbalance(const torch::Tensor& pi, const std::vector<int64_t>& rows_per_step);
// The same from the steps' mean memberships pbar [T, G].
torch::Tensor ImbalanceOfMeans(const torch::Tensor& mean);

// The memberships Pi the options ask for, from the edge head's log p and its straight-through draw.
torch::Tensor SocialMemberships(const torch::Tensor& log_p, const torch::Tensor& chosen, const ModelOptions& o);

// The null-mode prior's term (ModelOptions::null_prior): the sum over edges of KL(p(G | E) || prior),
// prior = (null, (1 - null) / (G - 1), ...) with the null mode first; log_p [E, G].
torch::Tensor NullPriorKl(const torch::Tensor& log_p, double null);

}  // namespace modescope::internal
