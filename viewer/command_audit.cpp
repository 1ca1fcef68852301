#include <cxxopts.hpp>
#include <iostream>

#include "analysis/audit.h"
#include "base/atomic_file.h"
#include "base/user_error.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/scene_flags.h"

namespace modescope {

int RunAudit(int argc, char** argv) {
  cxxopts::Options opts("modescope audit", "Statistics and anomalies of trajectory files (ETH/UCY text format).\n"
                                           "PATH may be a file, a split folder or a whole tree of .txt files.");
  AuditOptions o;
  std::string format = "md", out;
  opts.add_options()
      ("format", "md (readable tables) or json", cxxopts::value(format)->default_value("md"))
      ("out", "write the report to FILE (atomically) instead of stdout", cxxopts::value(out))
      ("teleport-mps", "a step faster than this (m/s) is a teleport", cxxopts::value(o.teleport_mps)->default_value("6"))
      ("collision-m", "two people closer than this (m) in one frame", cxxopts::value(o.collision_m)->default_value("0.2"))
      ("still-m", "a track that stays within this radius (m) never moves", cxxopts::value(o.still_m)->default_value("0.1"))
      ("max-warnings", "warnings listed per file", cxxopts::value(o.max_warnings)->default_value("20"))
      ("keep-going", "report a file that cannot be read as one anomaly line and audit the rest (exit code 3 then)")
      ("step-s", "seconds per step (instead of --fps)", cxxopts::value<double>())
      ("paths", "files or folders", cxxopts::value<std::vector<std::string>>())
      ("h,help", "show this help");
  SceneFlags scene;
  AddSceneFlags(opts, scene);
  opts.parse_positional({"paths"});
  opts.positional_help("PATH...");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope audit assets/data/eth_ucy --out audit.md"}))
    return 0;
  CheckUser(args.count("paths") > 0, "audit: expected at least one PATH (see modescope audit --help)");
  CheckUser(format == "md" || format == "json", "--format: expected md or json, got \"" + format + "\"");
  o.keep_going = args.count("keep-going") > 0;
  if (args.count("step-s")) {
    CheckUser(args.count("fps") == 0, "--step-s and --fps: give one");
    scene.fps = 1.0 / args["step-s"].as<double>();
  }
  o.scene = SceneOptionsOf(scene);
  const AuditReport report = Audit(args["paths"].as<std::vector<std::string>>(), o);
  const std::string text = format == "json" ? FormatAuditJson(report) : FormatAuditMarkdown(report);
  if (out.empty()) {
    std::cout << text;
  } else {
    WriteFileAtomically(out, text);
    std::cerr << "audit: " << report.total.files << " files, " << report.total.rows << " rows -> " << out << "\n";
  }
  for (const SkippedFile& f : report.skipped) std::cerr << "audit: skipped " << f.reason << "\n";
  // 3: the audit is complete but for the files it could not read.
  return report.skipped.empty() ? 0 : 3;
}

}  // namespace modescope
