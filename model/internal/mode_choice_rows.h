#pragma once
// Internal to model/: one edge's step 4 (mode_choice.h) as inline loops over its
// G scores, shared by the mode-choice node and the fused edge head (edge_head.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace modescope::internal {

// One row of [E, G]: log p = log_softmax(s), soft = softmax((log p + noise) / tau) and
// chosen = one-hot(argmax soft) - soft + soft, in the operation order of the ATen calls
// GumbelStraightThrough makes, so that the two agree to rounding.
template <typename T>
inline void ChooseRow(int64_t g, T tau, const T* se, const T* ne, T* lp, T* pe, T* so, T* ch) {
  T max_s = se[0];
  for (int64_t j = 1; j < g; ++j) max_s = std::max(max_s, se[j]);
  T sum = 0;
  for (int64_t j = 0; j < g; ++j) {
    pe[j] = std::exp(se[j] - max_s);  // p before normalising: one exp per mode, not two
    sum += pe[j];
  }
  const T log_sum = std::log(sum);
  T max_y = -std::numeric_limits<T>::infinity();
  for (int64_t j = 0; j < g; ++j) {
    lp[j] = se[j] - max_s - log_sum;
    pe[j] /= sum;
    so[j] = (lp[j] + ne[j]) / tau;  // y, softmaxed below
    max_y = std::max(max_y, so[j]);
  }
  T sum_y = 0;
  for (int64_t j = 0; j < g; ++j) {
    so[j] = std::exp(so[j] - max_y);
    sum_y += so[j];
  }
  int64_t best = 0;
  for (int64_t j = 0; j < g; ++j) {
    so[j] /= sum_y;
    if (so[j] > so[best]) best = j;  // the first of equal maxima, as argmax
  }
  for (int64_t j = 0; j < g; ++j) ch[j] = (T(j == best ? 1 : 0) - so[j]) + so[j];
}

// d scores of one row from d chosen (straight through: d soft = d chosen, then the softmax's
// Jacobian) and d log p, then through log_softmax. Either gradient may be absent (null).
template <typename T>
inline void ChooseRowBackward(int64_t g, T tau, const T* pe, const T* so, const T* dc, const T* dl, T* ds) {
  T dot = 0;
  if (dc)
    for (int64_t j = 0; j < g; ++j) dot += so[j] * dc[j];
  T sum = 0;
  for (int64_t j = 0; j < g; ++j) {
    ds[j] = (dc ? so[j] * (dc[j] - dot) / tau : T(0)) + (dl ? dl[j] : T(0));
    sum += ds[j];
  }
  for (int64_t j = 0; j < g; ++j) ds[j] -= pe[j] * sum;
}

}  // namespace modescope::internal
