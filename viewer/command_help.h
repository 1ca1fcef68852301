#pragma once
// Every command's --help: the options cxxopts lists, then worked examples.
#include <cxxopts.hpp>
#include <string>
#include <vector>

namespace modescope {

// When --help was given, prints the options and each example ("Example:" or "Examples:",
// one per line) to stdout and returns true: the command then returns 0 and does nothing else.
bool HelpShown(const cxxopts::Options& opts, const cxxopts::ParseResult& args, const std::vector<std::string>& examples);

}  // namespace modescope
