#pragma once
// Internal to model/: the coding rates of MCR^2 (paper Eqs. 5-7).
// Z holds one feature per row: [M, d]. Each log det uses the smaller of the
// d x d and M x M forms (Sylvester: det(I_d + a Z^T W Z) = det(I_M + a W Z Z^T)).
#include <torch/torch.h>

#include <vector>

namespace modescope::internal {

enum class LogDetForm { kAuto, kFeature /*d x d*/, kSample /*M x M*/ };

// log det(I + a Z^T diag(w) Z); w [M] (membership weights, 1 if undefined);
// a is a scalar tensor so that a = d / (tr(Pi) eps^2) carries its gradient.
torch::Tensor LogDetGram(const torch::Tensor& z, const torch::Tensor& w, const torch::Tensor& a,
                         LogDetForm form = LogDetForm::kAuto);

// Eq. (6): R(Z, eps) = 1/2 log det(I + d/(M eps^2) Z^T Z).
torch::Tensor CodingRate(const torch::Tensor& z, double eps2, LogDetForm form = LogDetForm::kAuto);

// Eq. (5): R_c(Z, eps | Pi) = sum_m tr(Pi^m)/(2M) log det(I + d/(tr(Pi^m) eps^2) Z^T Pi^m Z);
// pi [M, G] membership (one-hot rows, possibly straight-through). Empty modes are skipped.
torch::Tensor CodingRateOfModes(const torch::Tensor& z, const torch::Tensor& pi, double eps2,
                                LogDetForm form = LogDetForm::kAuto);

}  // namespace modescope::internal

namespace modescope::internal {

// R(Z) - R_c(Z | Pi), the quantity L_social maximises at one step; equal to
// CodingRate - CodingRateOfModes, with the backward written out (rate_reduction.cpp).
torch::Tensor RateReduction(const torch::Tensor& z, const torch::Tensor& pi, double eps2);

// RateReduction of several steps in one call: the rows of step t follow those of
// step t - 1 in z [M, d] and pi [M, G], rows_per_step[t] (>= 1) of them. Returns
// [T], entry t equal to RateReduction of step t's rows. Training's hot path: one
// autograd node for all steps, each step in the d x d or the M x M form,
// whichever is cheaper.
torch::Tensor RateReductionOverSteps(const torch::Tensor& z, const torch::Tensor& pi,
                                     const std::vector<int64_t>& rows_per_step, double eps2);

// The same of the L2-normalised rows z_i = s_i / |s_i| of slices (docs/MODEL.md step 5),
// the normalisation inside the one autograd node.
torch::Tensor RateReductionOfSlices(const torch::Tensor& slices, const torch::Tensor& pi,
                                    const std::vector<int64_t>& rows_per_step, double eps2);

}  // namespace modescope::internal
