// The golden test's main: it runs on the portable numerical path, which OpenBLAS reads from the
// environment when the process loads; so, like `modescope` (viewer/numerics_pin.cpp), it sets the
// path's variables (model/numerics.h, the one list) and starts itself again when OpenBLAS chose
// other kernels at load.
#define CATCH_CONFIG_RUNNER
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>

#include "model/numerics.h"

int main(int argc, char** argv) {
  const auto path = modescope::NumericPath::kPortable;
  for (const auto& [name, value] : modescope::MissingEnvironment(path)) setenv(name.c_str(), value.c_str(), 1);
  if (!modescope::LoadedBlasFollows(path) && !std::getenv("MODESCOPE_NUMERICS_RESTARTED")) {
    setenv("MODESCOPE_NUMERICS_RESTARTED", "1", 1);
    execv("/proc/self/exe", argv);
    std::perror("test_golden: cannot restart itself on the portable path");
    return 1;
  }
  return Catch::Session().run(argc, argv);
}
