// `gallery`: per mode, a contact sheet of the edges the model is most sure of.
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>

#include "base/user_error.h"
#include "model/compute_threads.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/gallery.h"
#include "viewer/scene_view.h"

namespace modescope {

int RunGallery(int argc, char** argv) {
  cxxopts::Options opts("modescope gallery",
                        "For each mode, the edges the model is most sure of (distinct scenes and times), each drawn "
                        "agent-centred as in the mode view (the agent red, the neighbour ringed), one contact sheet per "
                        "mode with the edge's scenario, distance, relative speed and probability under each tile.");
  GalleryJob job;
  GalleryOptions& go = job.go;
  GallerySheetOptions& so = job.so;
  opts.add_options()
      ("model", "checkpoint; several of one recipe: edges in their consensus mode, only those the runs agree on",
       cxxopts::value(job.models))
      ("min-agreement", "with several models: the share of runs that must agree on an edge's mode",
       cxxopts::value(job.min_agreement)->default_value("1"))
      ("data", "trajectory file or folder", cxxopts::value(job.data))
      ("out", "output folder (modeN.png, gallery.json)", cxxopts::value(job.out))
      ("per-mode", "edges per mode", cxxopts::value(go.per_mode)->default_value("12"))
      ("min-gap", "steps between two edges of one scene", cxxopts::value(go.min_gap_steps)->default_value("25"))
      ("seed", "order among equally confident edges", cxxopts::value(go.seed)->default_value("1"))
      ("cols", "tiles per row", cxxopts::value(so.cols)->default_value("4"))
      ("size", "WIDTHxHEIGHT of a tile", cxxopts::value(job.size)->default_value("480x320"))
      ("span", "metres across the tile's smaller side", cxxopts::value(so.span_m)->default_value("10"))
      ("background", "tiles on the camera image: scene (the shipped camera of each data file) or an IMAGE "
       "(with --homography)", cxxopts::value(so.background))
      ("homography", "3x3 homography from world metres to --background IMAGE's pixels", cxxopts::value(so.homography))
      ("dim", "how much the photo is faded toward white, 0 .. 1", cxxopts::value(so.dim)->default_value("0.3"))
      ("min-effect", "only edges that move the agent's forecast by at least METRES are candidates (each edge as "
                     "modelled against its neighbour left out, docs/MODES.md); the tiles draw the weaker edges thin and "
                     "grey; 0: every edge",
       cxxopts::value(so.min_effect_m)->default_value("0.05"))
      ("effects", "title each sheet with what its mode does to the forecast, the label by effect (modescope "
                  "effects: every edge's counterfactuals, about 8 s on zara1's test split)")
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope gallery --model assets/models/zara1-v1.pt --data assets/data/eth_ucy/zara1/test --out gallery/",
                     "modescope gallery --model assets/models/zara1-v1.pt --data assets/data/eth_ucy/zara1/test --effects --out gallery/   (sheets titled by what each mode does)"}))
    return 0;
  job.effects = args.count("effects") > 0;
  job.min_agreement_given = args.count("min-agreement") > 0;
  job.Check();
  SetComputeThreads(1);
  MakeGallery(job);
  std::fprintf(stderr, "gallery: -> %s\n", job.out.c_str());
  return 0;
}

}  // namespace modescope
