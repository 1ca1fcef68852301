// modescope: learn, compute and show pedestrian interaction modes.
#include <cstring>
#include <cxxopts.hpp>
#include <iostream>

#include "model/user_error.h"
#include "viewer/commands.h"

namespace {

void PrintUsage() {
  std::cout << "modescope: learn, compute and show how pedestrians interact in crowds.\n\n"
               "usage: modescope COMMAND [options]   (modescope COMMAND --help for its options)\n\ncommands:\n";
  for (const auto& c : modescope::Commands()) {
    std::cout << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    PrintUsage();
    return argc < 2 ? 2 : 0;
  }
  for (const auto& c : modescope::Commands()) {
    if (std::strcmp(argv[1], c.name) != 0) continue;
    try {
      return c.run(argc - 1, argv + 1);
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
  std::cerr << "modescope: unknown command \"" << argv[1] << "\" (modescope --help lists them)\n";
  return 2;
}
