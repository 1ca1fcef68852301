#pragma once
// The launcher's half of the numerical path (model/numerics.h): OpenBLAS reads its kernel choice
// from the environment when the process loads, before main, so a process whose environment is not
// the path's sets it and starts itself again, once.
#include <string>
#include <vector>

namespace modescope {

// Takes --numerics PATH (or --numerics=PATH) out of `args`, wherever it stands; without it the
// path is MODESCOPE_NUMERICS's when that names one, else portable. Throws UserError for a bad name.
std::string TakeNumericsFlag(std::vector<std::string>& args);

// Puts this process on `path` ("portable" or "fastest"): sets the variables it lacks and, where
// the OpenBLAS it loaded chose other kernels, re-executes /proc/self/exe with `argv` (does not
// return then).
// Throws UserError when the re-execution fails.
void PinNumerics(const std::string& path, char** argv);

}  // namespace modescope
