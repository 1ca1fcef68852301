#pragma once
// Internal to model/: the coding rates of MCR^2 (paper Eqs. 5-7).
// Z holds one feature per row: [M, d]. Each log det uses the smaller of the
// d x d and M x M forms (Sylvester: det(I_d + a Z^T W Z) = det(I_M + a W Z Z^T)).
#include <torch/torch.h>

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

// R(Z) - R_c(Z | Pi), the quantity L_social maximises at one step. Equal to
// CodingRate - CodingRateOfModes, but when d <= M (the training hot path) the
// Grams come from each mode's own rows, all G + 1 log dets from one batched
// Cholesky, and the backward is written out (coding_rate.cpp).
torch::Tensor RateReduction(const torch::Tensor& z, const torch::Tensor& pi, double eps2);

}  // namespace modescope::internal
