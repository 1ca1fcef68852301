#pragma once
// Internal to model/: L_social of a batch whose edges are spread over the ranks of a
// data-parallel run (docs/DISTRIBUTED.md), without sending a single edge row.
//
// A step's coding rates depend on its rows only through sums over them: the Grams
// Z^T Pi^m Z of each mode, the mode counts tr(Pi^m) and the row count M. So each rank
// sums its own rows (RateSumsOfRows), one all-reduce adds the ranks' sums, each rank factors
// its share of the d x d matrices (FactorsOfSums), one all-gather hands every rank all of
// them, and every rank takes the coding rates and their gradients (SocialTermFromSums). The value is the whole
// batch's, the same on every rank; its gradient reaches this rank's rows only, so the
// parameter gradients summed over ranks are the gradients of one process's loss.
#include <torch/torch.h>

#include <vector>

#include "model/model_options.h"

namespace modescope::internal {

// This rank's sums for steps t = 0..T-1: per step the upper triangles of the G mode Grams
// of the L2-normalised rows, then tr(Pi^m) for each mode, then the row count. slices [M, d]
// and pi [M, G] hold the steps' rows one step after the other, rows_per_step[t] (>= 0) of
// them. Returns a flat float tensor (no gradient) that the ranks sum elementwise.
torch::Tensor RateSumsOfRows(const torch::Tensor& slices, const torch::Tensor& pi,
                             const std::vector<int64_t>& rows_per_step, const ModelOptions& o);

// The factorisations the summed sums ask for, shared out: of the steps with two rows or more, the
// i-th goes to part i mod parts. Returns this part's rows, padded to the same count on every part
// (ceil(included / parts), at least 1), each FactorWidth(o) wide: the upper triangles of
// S_k = (I + a_k Gram_k)^-1 for k = 0..G, then the G + 1 log dets. The ranks gather them.
torch::Tensor FactorsOfSums(const torch::Tensor& summed, int64_t steps, const ModelOptions& o, int part, int parts);
int64_t FactorWidth(const ModelOptions& o);

// The batch's L_social from the ranks' summed sums and every part's factors (factors[q] from
// part q): the mean over the steps with two rows or more of -lambda (R - R_c) + balance *
// KL(mean pi || uniform), as SocialTermOverSteps gives it for one process holding every row (the
// d x d form at every step). The gradient flows to this rank's slices and pi. Returns a scalar;
// *included (if given) the number of steps averaged (0: the value is 0 and has no gradient).
torch::Tensor SocialTermFromSums(const torch::Tensor& slices, const torch::Tensor& pi,
                                 const std::vector<int64_t>& rows_per_step, const torch::Tensor& summed,
                                 const std::vector<torch::Tensor>& factors, const ModelOptions& o,
                                 int64_t* included = nullptr);

}  // namespace modescope::internal
