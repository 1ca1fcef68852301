#pragma once
// Internal to model/: the float matrix products of training's two hot paths
// (the rate reduction's backward and the LSTM sequence). This workplace pins
// OpenBLAS to its Haswell (AVX2) kernels (OPENBLAS_CORETYPE, set because older
// OpenBLAS builds miscompute on some processors); on a CPU with AVX-512 these
// products run in Eigen built for AVX-512 instead, about 1.8x faster here
// (docs/BENCHMARKS.md). Other dtypes and CPUs use ATen's mm.
#include <torch/torch.h>

namespace modescope::internal {

// out = a b, or out += a b with accumulate. a [m, k] and b [k, n] may be
// transposed views; out [m, n] must have unit column stride.
void MatMulInto(torch::Tensor out, const torch::Tensor& a, const torch::Tensor& b, bool accumulate = false);

// a b as a new [m, n] tensor.
torch::Tensor MatMul(const torch::Tensor& a, const torch::Tensor& b);

}  // namespace modescope::internal
