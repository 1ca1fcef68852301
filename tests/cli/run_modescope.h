#pragma once
// Runs the `modescope` binary for end-to-end tests, capturing exit code, stdout and stderr.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/test_util.h"

namespace modescope {

struct Run {
  int code = -1;
  std::string out, err;
};

// Runs a shell command line with stdout and stderr captured in `dir`.
inline Run Shell(const std::string& command, const test::TempDir& dir) {
  const std::string out = dir.Path("stdout.txt"), err = dir.Path("stderr.txt");
  const std::string cmd = "( " + command + " ) >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Runs `modescope ARGS` with stdout and stderr captured in `dir`.
inline Run Modescope(const std::string& args, const test::TempDir& dir) {
  return Shell(std::string(MODESCOPE_BINARY) + " " + args, dir);
}

inline size_t Lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

// A train.log without its "# " provenance lines (model/trainer.cpp): the CSV header and rows.
inline std::string LogTable(const std::string& path) {
  std::ifstream in(path);
  std::string table, line;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) table += line + "\n";
  return table;
}

}  // namespace modescope
