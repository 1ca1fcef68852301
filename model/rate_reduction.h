#pragma once
// The social loss's measure on rows handed in from outside the network (analysis/rate_reduction_check:
// does the social loss see the modes?), through the same coding-rate code training uses.
#include <Eigen/Core>
#include <vector>

namespace modescope {

// R(Z) - R_c(Z | Pi) of one set of rows (paper Eqs. 5-7) as the social loss takes it: each
// row L2-normalised, one mode per row (0-based, below `modes`; an empty mode is skipped).
// Needs at least two rows.
double RateReductionOfRows(const Eigen::MatrixXf& rows, const std::vector<int>& mode, int modes, double eps2);

}  // namespace modescope
