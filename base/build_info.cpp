#include "base/build_info.h"

#include "git_version.h"

namespace modescope {

BuildInfo ThisBuild() {
  BuildInfo b;
  b.version = MODESCOPE_VERSION;
  b.git_commit = MODESCOPE_GIT_COMMIT;
  b.git_dirty = MODESCOPE_GIT_DIRTY;
  b.compiler = MODESCOPE_COMPILER;
  b.flags = MODESCOPE_CXX_FLAGS;
  b.flags.erase(0, b.flags.find_first_not_of(' '));  // CMAKE_CXX_FLAGS is often empty
  b.build_type = MODESCOPE_BUILD_TYPE;
  return b;
}

std::string VersionLine(const BuildInfo& b) {
  std::string line = b.version + " (git " + b.git_commit.substr(0, 12);
  if (b.git_dirty == "true") line += ", with uncommitted changes";
  else if (b.git_dirty == "unknown") line += ", state unknown";
  return line + ")";
}

}  // namespace modescope
