// modescope: learn, compute and show pedestrian interaction modes.
#include <malloc.h>

#include <cctype>
#include <cstring>
#include <string>
#include <vector>
#include <cxxopts.hpp>
#include <iostream>

#include "base/user_error.h"
#include "model/numerics.h"
#include "viewer/commands.h"
#include "viewer/numerics_flag.h"

namespace {

void PrintUsage() {
  std::cout << "modescope: learn, compute and show how pedestrians interact in crowds.\n\n"
               "usage: modescope COMMAND [options]   (modescope COMMAND --help for its options)\n\ncommands:\n";
  for (const auto& c : modescope::Commands()) {
    std::cout << "  " << c.name << std::string(modescope::CommandColumnWidth() - std::strlen(c.name), ' ') << c.summary << "\n";
  }
  std::cout << "\noptions of every command:\n"
               "  --numerics PATH  portable (default): the same sums on every x86-64 CPU with AVX2, so the same\n"
               "                   command gives the same model anywhere; fastest: each library's own choice for\n"
               "                   this CPU (docs/RELIABILITY.md). Also MODESCOPE_NUMERICS=PATH.\n"
               "  --version        this build's version and libraries, and the numerical path\n";
}

// cxxopts reads one-letter option names only as short options ("-k 20"); the
// documented spelling is "--k 20", so one-letter long options are rewritten.
std::vector<std::string> NormalizeArgs(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  for (std::string& a : args) {
    if (a.size() >= 3 && a[0] == '-' && a[1] == '-' && std::isalpha(static_cast<unsigned char>(a[2])) &&
        (a.size() == 3 || a[3] == '=')) {
      a = "-" + a.substr(2, 1) + (a.size() > 4 ? a.substr(4) : "");
    }
  }
  return args;
}

// Every step of a rollout or training pass allocates and frees tensors of up to
// hundreds of MB. glibc would hand each back to the kernel (mmap/trim) and fault
// it in again next step; keeping them in the heap made univ sampling about 4.5x
// faster here when GLIBC_TUNABLES is not set (docs/BENCHMARKS.md).
void KeepFreedMemoryForReuse() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace

int main(int argc, char** argv) {
  KeepFreedMemoryForReuse();
  std::vector<std::string> all(argv + 1, argv + argc);
  try {
    const std::string numerics = modescope::TakeNumericsFlag(all);
    const bool help = all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help";
    if (!help) modescope::PinNumericPath(modescope::ParseNumericPath(numerics), argv);  // may start this process again, pinned
  } catch (const modescope::UserError& e) {
    std::cerr << "modescope: error: " << e.what() << "\n";
    return 2;
  }
  if (all.empty() || all[0] == "--help" || all[0] == "-h" || all[0] == "help") {
    PrintUsage();
    return all.empty() ? 2 : 0;
  }
  if (all[0] == "--version") return modescope::PrintVersion();
  for (const auto& c : modescope::Commands()) {
    if (all[0] != c.name) continue;
    std::vector<char*> raw;
    for (std::string& a : all) raw.push_back(a.data());
    std::vector<std::string> args = NormalizeArgs(static_cast<int>(raw.size()), raw.data());
    std::vector<char*> ptrs;
    for (std::string& a : args) ptrs.push_back(a.data());
    try {
      return c.run(static_cast<int>(ptrs.size()), ptrs.data());
    } catch (const cxxopts::exceptions::exception& e) {
      std::cerr << "modescope " << c.name << ": " << e.what() << "\n";
      return 2;
    } catch (const modescope::UserError& e) {
      std::cerr << "modescope " << c.name << ": error: " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "modescope " << c.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "modescope: unknown command \"" << all[0] << "\" (modescope --help lists them)\n";
  return 2;
}
