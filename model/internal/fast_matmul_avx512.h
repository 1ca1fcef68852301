#pragma once
// Internal to model/: the AVX-512 build of a float product (fast_matmul.h). Its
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

// out (row-major, row stride ldo) = a b, or += a b. Call only where the CPU has AVX-512 F, DQ, BW and VL.
void Avx512MatMul(float* out, int64_t ldo, const FloatMatrix& a, const FloatMatrix& b, bool accumulate);

}  // namespace modescope::internal
