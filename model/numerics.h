#pragma once
// The numerical path: which CPU kernels compute a run's float sums. Three libraries pick
// kernels for the CPU they find (OpenBLAS when it loads, ATen and oneDNN at their first call,
// our Eigen kernels built for AVX-512), and each choice changes the rounding of the sums; over
// a 40-epoch training that is a different model (docs/RELIABILITY.md, "One numerical path").
//   portable  one path on every x86-64 CPU with AVX2 and FMA: OpenBLAS's Haswell kernels,
//             ATen's AVX2 kernels, oneDNN capped at AVX2, one thread each, our AVX-512
//             kernels off. The default.
//   fastest   whatever each library picks for this CPU (and the environment says).
// The environment is the pin: ATen, oneDNN and our kernels read it at first use, OpenBLAS when it
// loads, before main runs; so the launcher sets it and re-executes itself when the OpenBLAS it loaded
// chose other kernels (PinNumericPath, LoadedBlasFollows).
#include <string>
#include <utility>
#include <vector>

namespace modescope {

enum class NumericPath { kPortable, kFastest };

// "portable" or "fastest"; throws UserError naming --numerics.
NumericPath ParseNumericPath(const std::string& name);
const char* Name(NumericPath path);

// The variables the portable path sets, and their values, in the order they are set.
const std::vector<std::pair<std::string, std::string>>& PortableEnvironment();

// The variable that tells a process (and the ranks and tools it starts) which path it is on.
constexpr const char* kNumericsVariable = "MODESCOPE_NUMERICS";
// Set to 0 to keep modescope's own AVX-512 kernels off on a CPU that has them.
constexpr const char* kAvx512Variable = "MODESCOPE_AVX512";

// The variables (name=value) that differ from what `path` needs in this process's environment:
// empty when it already runs on the path. The fastest path needs only kNumericsVariable.
std::vector<std::pair<std::string, std::string>> MissingEnvironment(NumericPath path);

// Once the environment holds the path: whether the OpenBLAS already loaded runs on its kernels
// (it reads OPENBLAS_CORETYPE only when it loads; the rest is read at first use, or set here:
// OpenBLAS's thread count). False means the process must start again to be on the path.
bool LoadedBlasFollows(NumericPath path);

// Puts this process on `path`: sets the variables it lacks (a fastest process started by a portable
// one first drops the inherited pins) and, where the OpenBLAS it loaded chose other kernels,
// re-executes /proc/self/exe with `argv` once (does not return then). `modescope` and the golden
// test call it first thing. Throws UserError when the re-execution fails.
void PinNumericPath(NumericPath path, char** argv);

// The same for a library caller that cannot start again (the Python module): sets the variables
// `path` lacks and says whether the OpenBLAS already loaded follows them (false: its kernels are
// its own choice for this CPU, so sums may differ from the command's in the last bits).
bool PinNumericPathInProcess(NumericPath path);

// What computes this process's sums, read from the process itself (for checkpoints, logs,
// `modescope --version` and `info`).
struct NumericsReport {
  std::string path;             // "portable", "fastest", or "unpinned" (a library caller that set nothing)
  std::string cpu;              // the CPU's model name (/proc/cpuinfo)
  std::string openblas_core;    // the kernels OpenBLAS chose ("Haswell"), or "unknown"
  std::string openblas_config;  // OpenBLAS's build line (version, DYNAMIC_ARCH, threads)
  std::string aten_capability;  // ATEN_CPU_CAPABILITY as set, or "detected"
  bool avx512_kernels = false;  // modescope's AVX-512 kernels in use
};
NumericsReport CurrentNumerics();

}  // namespace modescope
