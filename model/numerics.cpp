#include "model/numerics.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <cctype>
#include <cstdlib>
#include <fstream>

#include "base/user_error.h"
#include "model/internal/fast_linalg.h"

namespace modescope {

NumericPath ParseNumericPath(const std::string& name) {
  if (name == "portable") return NumericPath::kPortable;
  if (name == "fastest") return NumericPath::kFastest;
  throw UserError("--numerics: expected portable or fastest, got '" + name + "'");
}

const char* Name(NumericPath path) { return path == NumericPath::kPortable ? "portable" : "fastest"; }

const std::vector<std::pair<std::string, std::string>>& PortableEnvironment() {
  // Haswell is OpenBLAS's AVX2+FMA kernel set, the newest every AVX2 CPU (Intel since 2013, AMD Zen)
  // runs; its blocking sizes are constants, not read off the CPU's caches. One thread each: a split
  // of a sum over threads depends on the thread count.
  static const std::vector<std::pair<std::string, std::string>> env = {
      {"OPENBLAS_CORETYPE", "Haswell"},
      {"OPENBLAS_NUM_THREADS", "1"},
      {"ATEN_CPU_CAPABILITY", "avx2"},
      {"ONEDNN_MAX_CPU_ISA", "AVX2"},
      {"DNNL_MAX_CPU_ISA", "AVX2"},
      {"OMP_NUM_THREADS", "1"},
      {kAvx512Variable, "0"},
      {kNumericsVariable, "portable"},
  };
  return env;
}

namespace {

std::string Env(const std::string& name) {
  const char* v = std::getenv(name.c_str());
  return v ? v : "";
}

std::string CpuModelName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    const size_t start = line.find_first_not_of(' ', colon + 1);
    return start == std::string::npos ? "unknown" : line.substr(start);
  }
  return "unknown";
}

// OpenBLAS's own answers, when it is the BLAS LibTorch loaded (Debian's alternatives may name another).
std::string OpenBlasString(const char* symbol) {
  using Fn = char* (*)();
  auto fn = reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, symbol));
  if (!fn) return "unknown";
  const char* s = fn();
  std::string out = s ? s : "unknown";
  while (!out.empty() && (out.back() == ' ' || out.back() == '\n')) out.pop_back();
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> MissingEnvironment(NumericPath path) {
  std::vector<std::pair<std::string, std::string>> missing;
  if (path == NumericPath::kFastest) {
    if (Env(kNumericsVariable) != "fastest") missing.emplace_back(kNumericsVariable, "fastest");
    return missing;
  }
  for (const auto& [name, value] : PortableEnvironment())
    if (Env(name) != value) missing.emplace_back(name, value);
  return missing;
}

bool LoadedBlasFollows(NumericPath path) {
  if (path == NumericPath::kFastest) return true;
  using SetThreads = void (*)(int);
  if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
  const std::string core = OpenBlasString("openblas_get_corename");
  if (core == "unknown") return true;  // not OpenBLAS: nothing a restart would change
  std::string wanted = PortableEnvironment().front().second, lower;
  for (char c : core) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (char& c : wanted) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower == wanted;
}

NumericsReport CurrentNumerics() {
  NumericsReport r;
  const std::string path = Env(kNumericsVariable);
  if (path == "portable") r.path = MissingEnvironment(NumericPath::kPortable).empty() ? "portable" : "unpinned";
  else if (path == "fastest") r.path = "fastest";
  else r.path = "unpinned";
  r.cpu = CpuModelName();
  r.openblas_core = OpenBlasString("openblas_get_corename");
  r.openblas_config = OpenBlasString("openblas_get_config");
  const std::string aten = Env("ATEN_CPU_CAPABILITY");
  r.aten_capability = aten.empty() ? "detected" : aten;
  r.avx512_kernels = internal::UseAvx512Kernels();
  return r;
}

void PinNumericPath(NumericPath path, char** argv) {
  constexpr const char* kRestarted = "MODESCOPE_NUMERICS_RESTARTED";
  const bool restarted = std::getenv(kRestarted) != nullptr;
  unsetenv(kRestarted);  // the processes this one starts pin themselves afresh
  bool restart = false;
  if (path == NumericPath::kFastest) {
    // A process started by a portable one inherits its pins: the fastest path drops them.
    const char* inherited = std::getenv(kNumericsVariable);
    if (inherited && !std::strcmp(inherited, "portable")) {
      for (const auto& [var, value] : PortableEnvironment()) unsetenv(var.c_str());
      restart = true;
    }
  }
  const auto missing = MissingEnvironment(path);
  for (const auto& [var, value] : missing) setenv(var.c_str(), value.c_str(), 1);
  if (!LoadedBlasFollows(path)) restart = true;
  if (!restart || restarted) return;  // once only, whatever the environment does
  setenv(kRestarted, "1", 1);
  execv("/proc/self/exe", argv);
  throw UserError(std::string("--numerics ") + Name(path) + ": cannot restart modescope with its environment (" +
                  std::strerror(errno) + "); set it yourself (docs/RELIABILITY.md) or use --numerics fastest");
}

bool PinNumericPathInProcess(NumericPath path) {
  for (const auto& [var, value] : MissingEnvironment(path)) setenv(var.c_str(), value.c_str(), 1);
  return LoadedBlasFollows(path);
}

}  // namespace modescope
