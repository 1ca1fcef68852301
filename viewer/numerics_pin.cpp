#include "viewer/numerics_pin.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "base/user_error.h"
#include "model/numerics.h"

namespace modescope {

std::string TakeNumericsFlag(std::vector<std::string>& args) {
  std::string path;
  for (size_t i = 0; i < args.size();) {
    if (args[i] == "--numerics") {
      CheckUser(i + 1 < args.size(), "--numerics: expected portable or fastest");
      path = args[i + 1];
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
    } else if (args[i].rfind("--numerics=", 0) == 0) {
      path = args[i].substr(11);
      args.erase(args.begin() + static_cast<long>(i));
    } else {
      ++i;
    }
  }
  if (path.empty()) {
    const char* env = std::getenv(kNumericsVariable);
    path = env && (!std::strcmp(env, "portable") || !std::strcmp(env, "fastest")) ? env : "portable";
  }
  ParseNumericPath(path);  // one line naming --numerics for anything else
  return path;
}

void PinNumerics(const std::string& name, char** argv) {
  constexpr const char* kRestarted = "MODESCOPE_NUMERICS_RESTARTED";
  const NumericPath path = ParseNumericPath(name);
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
  throw UserError(std::string("--numerics ") + name + ": cannot restart modescope with its environment (" +
                  std::strerror(errno) + "); set it yourself (docs/RELIABILITY.md) or use --numerics fastest");
}

}  // namespace modescope
