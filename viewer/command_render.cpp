// `render`: one view of a scene at a frame as PNG, SVG or PDF (`video` and `sheet`: command_video.cpp,
// command_sheet.cpp; their shared flags: view_flags.h).
#include <cxxopts.hpp>
#include <iostream>

#include "base/user_error.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/view_flags.h"

namespace modescope {

int RunRender(int argc, char** argv) {
  cxxopts::Options opts("modescope render", "One view of a scene at a frame, as PNG, SVG or PDF (by --out's extension): modes (paper Fig. 6: one agent's "
                                            "edges by mode), edges (every agent's), fan (sampled futures) or both.");
  ViewArgs a;
  int frame = 0;
  AddViewFlags(opts, a, "modes");
  opts.add_options()("frame", "frame id (for fans: the last observed step)", cxxopts::value(frame));
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope render --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt --model assets/models/zara1-v1.pt --frame 800 --agent 17 --view both --out fig.png",
                     "modescope render ... --background scene --out fig.pdf   (on the camera image, vector)",
                     "modescope render ... --view fan --predictions my-model.csv --out fan.png   (another predictor's samples)",
                     "modescope render --data ... --predictions my-model.ndjson --frame 800 --out fan.png   (no model: the file's fan alone)"}))
    return 0;
  CheckUser(args.count("frame") > 0, "--frame F is required");
  const PreparedView p = PrepareView(a, args);
  SceneViewer viewer(p.scene, ModelOf(p), a.view);
  AttachView(viewer, p);
  viewer.Write(frame, a.out);
  std::cerr << "render: " << a.out << "\n";
  return 0;
}

}  // namespace modescope
