#pragma once
// Internal to model/: the AVX-512 build of the float products and factorisations (fast_linalg.h). Its
// .cpp is compiled with AVX-512 flags and includes only Eigen, so nothing else
// of the program is built for an instruction set the machine may lack.
#include <cstdint>

namespace modescope::internal {

// One operand: a matrix of rows x cols floats, row-major (element (r, c) at
// data[r * stride + c]) or column-major (at data[c * stride + r]).
struct FloatMatrix {
  const float* data;
  int64_t rows, cols, stride;
  bool row_major;
};

// Call these only where the CPU has AVX-512 F, DQ, BW and VL.

// out (row-major, row stride ldo) = a b, or += a b.
void Avx512MatMul(float* out, int64_t ldo, const FloatMatrix& a, const FloatMatrix& b, bool accumulate);

// l = the lower Cholesky factor of the SPD d x d matrix a (both row-major, contiguous; zeros above the diagonal).
void Avx512Cholesky(const float* a, float* l, int64_t d);

// s = (l l^T)^-1 for a lower Cholesky factor l (both row-major, contiguous).
void Avx512InverseFromCholesky(const float* l, float* s, int64_t d);

}  // namespace modescope::internal
