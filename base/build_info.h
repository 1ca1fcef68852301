#pragma once
// What built this binary, compiled in: the checkout's commit and whether tracked files differed
// from it, the compiler, its flags and the build type. Checkpoints, logs and --version carry it.
#include <string>

namespace modescope {

struct BuildInfo {
  std::string version;     // project version, e.g. "0.1"
  std::string git_commit;  // 40 hex digits, or "unknown" (built outside a git checkout)
  std::string git_dirty;   // "true", "false" or "unknown"
  std::string compiler;    // e.g. "GNU 12.2.0"
  std::string flags;       // the C++ flags of the build type
  std::string build_type;  // e.g. "Release"
};

BuildInfo ThisBuild();

// "0.1 (git 1a2b3c4d5e6f, dirty)" and the like.
std::string VersionLine(const BuildInfo& b);

}  // namespace modescope
