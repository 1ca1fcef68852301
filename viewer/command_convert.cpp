// `convert IN OUT`: a trajectory file from one format into another (model/data/formats/).
#include <cxxopts.hpp>
#include <fstream>
#include <iostream>
#include <sstream>

#include "base/atomic_file.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "model/data/formats/trajectory_file.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"

namespace modescope {

int RunConvert(int argc, char** argv) {
  cxxopts::Options opts("modescope convert",
                        "Convert a trajectory file between our four columns (`frame ped x y`, `?` for unknown), ETH's "
                        "obsmat.txt, CSV with a header and TrajNet++ .ndjson. Frames, ids, positions and unknowns "
                        "survive every round trip; TrajNet++ scene records survive ndjson to ndjson only.");
  std::string from, to;
  opts.add_options()
      ("from", "format of IN: text, obsmat, csv or ndjson (default: by its name)", cxxopts::value(from))
      ("to", "format of OUT (default: by its name)", cxxopts::value(to))
      ("files", "IN OUT", cxxopts::value<std::vector<std::string>>())
      ("h,help", "show this help");
  opts.parse_positional({"files"});
  opts.positional_help("IN OUT");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope convert crowds_zara01.txt crowds_zara01.ndjson"})) {
    // Forecasts are not trajectories and are not converted, but a user looking for file formats looks here.
    std::cout << "\nPredictions files (any predictor's forecasts, for eval/render/video/sheet/inspect/report "
                 "--predictions; README):\n"
                 "  CSV     scene,obs_frame,agent,sample,frame,x,y   one row per predicted position: scene the data\n"
                 "          file's name, obs_frame the window's last observed frame, sample 0..K-1, frame the\n"
                 "          predicted frame, x and y in metres, e.g.\n"
                 "            crowds_zara01.txt,800,17,0,810,4.21,6.03\n"
                 "  ndjson  TrajNet++'s: {\"track\": {\"f\": 810, \"p\": 17, \"x\": 4.21, \"y\": 6.03,\n"
                 "          \"prediction_number\": 0, \"scene_id\": 3}} per predicted position, the file named after\n"
                 "          its data file (crowds_zara01.ndjson)\n"
                 "  modescope sample --format csv|ndjson writes a model's own in both.\n";
    return 0;
  }
  CheckUser(args.count("files") && args["files"].as<std::vector<std::string>>().size() == 2,
            "convert: expected IN and OUT (modescope convert --help)");
  const auto files = args["files"].as<std::vector<std::string>>();
  const std::string& in_path = files[0];
  const std::string& out_path = files[1];
  const TrajectoryFile file = ReadTrajectory(ReadTextFile(in_path, "the trajectory file"), in_path, FormatOf(in_path, from, "--from"));
  const TrajectoryFormat out_format = FormatOf(out_path, to, "--to");
  WriteFileAtomically(out_path, WriteTrajectory(file, out_format));
  long unknown = 0;
  for (const TrajectoryRow& r : file.rows) unknown += !r.known;
  std::cerr << "convert: " << file.rows.size() << " rows (" << unknown << " unknown) -> " << out_path << " ("
            << Name(out_format) << ")";
  if (!file.scenes.empty() && out_format != TrajectoryFormat::kNdjson) {
    std::cerr << "; its " << file.scenes.size() << " TrajNet++ scene records have no place there and are left out";
  }
  std::cerr << "\n";
  return 0;
}

}  // namespace modescope
