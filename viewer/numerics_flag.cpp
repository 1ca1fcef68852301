#include "viewer/numerics_flag.h"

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

}  // namespace modescope
