#include "viewer/command_help.h"

#include <iostream>

namespace modescope {

bool HelpShown(const cxxopts::Options& opts, const cxxopts::ParseResult& args, const std::vector<std::string>& examples) {
  if (!args.count("help")) return false;
  std::cout << opts.help();
  if (examples.size() == 1) {
    std::cout << "\nExample: " << examples[0] << "\n";
  } else if (!examples.empty()) {
    std::cout << "\nExamples:\n";
    for (const std::string& e : examples) std::cout << "  " << e << "\n";
  }
  return true;
}

}  // namespace modescope
