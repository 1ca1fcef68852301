// The golden test's main: it runs on the portable numerical path, which OpenBLAS reads from the
// environment when the process loads; so, like `modescope`, it puts itself on the path first
// (PinNumericPath, model/numerics.h: the one list, and a restart when OpenBLAS chose other kernels).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#include <cstdio>

#include "base/user_error.h"
#include "model/numerics.h"

int main(int argc, char** argv) {
  try {
    modescope::PinNumericPath(modescope::NumericPath::kPortable, argv);
  } catch (const modescope::UserError& e) {
    std::fprintf(stderr, "test_golden: %s\n", e.what());
    return 1;
  }
  return Catch::Session().run(argc, argv);
}
