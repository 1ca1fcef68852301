#pragma once
// Internal to model/: the float dense linear algebra of training's two hot paths
// (the rate reduction and the LSTM sequence): products and SPD factorisations. On the portable
// numerical path (model/numerics.h, the default) they run in ATen on OpenBLAS's Haswell (AVX2)
// kernels, the same sums on every AVX2 CPU; on the fastest path, on a CPU with AVX-512, in Eigen
// built for AVX-512 instead, products about 1.8x faster (docs/BENCHMARKS.md), with other roundings.
#include <torch/torch.h>

namespace modescope::internal {

// Whether the CPU has the AVX-512 subsets (F, DQ, BW, VL) the *_avx512.cpp files are built for.
bool CpuHasAvx512();

// Whether these functions use the AVX-512 kernels: the CPU has them and the environment does not
// turn them off (MODESCOPE_AVX512=0, which the portable path sets). Read once per process.
bool UseAvx512Kernels();

// out = a b, or out += a b with accumulate. a [m, k] and b [k, n] may be
// transposed views; out [m, n] must have unit column stride.
void MatMulInto(torch::Tensor out, const torch::Tensor& a, const torch::Tensor& b, bool accumulate = false);

// a b as a new [m, n] tensor.
torch::Tensor MatMul(const torch::Tensor& a, const torch::Tensor& b);

// Lower Cholesky factors of symmetric positive definite matrices [..., d, d]
// (no check: callers pass I + a Gram, positive definite by construction).
torch::Tensor SpdCholesky(const torch::Tensor& mats);

// The inverses (L L^T)^-1 of lower Cholesky factors [..., d, d].
torch::Tensor InverseFromCholesky(const torch::Tensor& chol);

}  // namespace modescope::internal
