#pragma once
// The `modescope` subcommands. Each parses its options (cxxopts) into an
// options struct and calls a library function; `main` maps names to these.
#include <string>
#include <vector>

namespace modescope {

using CommandFn = int (*)(int argc, char** argv);

struct Command {
  const char* name;
  CommandFn run;
  const char* summary;
};

// The table of subcommands, in the order `modescope --help` lists them.
const std::vector<Command>& Commands();

int RunAudit(int argc, char** argv);
int RunTrain(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunCalibrate(int argc, char** argv);
int RunSample(int argc, char** argv);
int RunBench(int argc, char** argv);
int RunRender(int argc, char** argv);
int RunVideo(int argc, char** argv);
int RunSheet(int argc, char** argv);
int RunModes(int argc, char** argv);
int RunStats(int argc, char** argv);
int RunNeighborhoods(int argc, char** argv);
int RunReport(int argc, char** argv);
int RunAgree(int argc, char** argv);
int RunRateCheck(int argc, char** argv);
int RunEffects(int argc, char** argv);
int RunOrderModes(int argc, char** argv);
int RunGallery(int argc, char** argv);
int RunConvert(int argc, char** argv);
int RunCalibrateScene(int argc, char** argv);
int RunInspect(int argc, char** argv);
int RunInfo(int argc, char** argv);
// `modescope --version`.
int PrintVersion();

// The width of `modescope --help`'s name column: the longest name and two spaces.
size_t CommandColumnWidth();

// Where the shipped assets live (data, models): $MODESCOPE_ASSETS or the
// source tree's assets/ folder the binary was built from.
std::string AssetsDir();

}  // namespace modescope
