#pragma once
// The launcher's half of the numerical path (model/numerics.h, PinNumericPath): which path the
// command line asks for.
#include <string>
#include <vector>

namespace modescope {

// Takes --numerics PATH (or --numerics=PATH) out of `args`, wherever it stands; without it the
// path is MODESCOPE_NUMERICS's when that names one, else portable. Throws UserError for a bad name.
std::string TakeNumericsFlag(std::vector<std::string>& args);

}  // namespace modescope
