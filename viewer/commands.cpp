#include <cstdlib>

#include "viewer/commands.h"

namespace modescope {

const std::vector<Command>& Commands() {
  static const std::vector<Command> table = {
      {"audit", RunAudit, "statistics and anomalies of trajectory files, splits or trees"},
  };
  return table;
}

std::string AssetsDir() {
  if (const char* env = std::getenv("MODESCOPE_ASSETS"); env && *env) return env;
  return MODESCOPE_ASSETS_DIR;
}

}  // namespace modescope
