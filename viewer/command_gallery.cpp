// `gallery`: per mode, a contact sheet of the edges the model is most sure of.
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>

#include "model/compute_threads.h"
#include "analysis/edges_that_matter.h"
#include "analysis/mode_effects.h"
#include "base/output_folder.h"
#include "base/user_error.h"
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
  std::string data, out, size = "480x320";
  std::vector<std::string> models;
  double min_agreement = 1;
  GalleryOptions go;
  GallerySheetOptions so;
  opts.add_options()
      ("model", "checkpoint; several of one recipe: edges in their consensus mode, only those the runs agree on",
       cxxopts::value(models))
      ("min-agreement", "with several models: the share of runs that must agree on an edge's mode",
       cxxopts::value(min_agreement)->default_value("1"))
      ("data", "trajectory file or folder", cxxopts::value(data))
      ("out", "output folder (modeN.png, gallery.json)", cxxopts::value(out))
      ("per-mode", "edges per mode", cxxopts::value(go.per_mode)->default_value("12"))
      ("min-gap", "steps between two edges of one scene", cxxopts::value(go.min_gap_steps)->default_value("25"))
      ("seed", "order among equally confident edges", cxxopts::value(go.seed)->default_value("1"))
      ("cols", "tiles per row", cxxopts::value(so.cols)->default_value("4"))
      ("size", "WIDTHxHEIGHT of a tile", cxxopts::value(size)->default_value("480x320"))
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
  CheckUser(!models.empty() && !data.empty() && !out.empty(), "gallery: --model, --data and --out are required");
  CheckUser(min_agreement > 0 && min_agreement <= 1, "--min-agreement: expected a share in (0, 1]");
  CheckUser(models.size() >= 2 || args.count("min-agreement") == 0, "--min-agreement: needs several --model runs");
  ViewOptions sized;
  sized.ParseSize(size);
  sized.dim = so.dim;
  sized.background = so.background;
  sized.homography = so.homography;
  sized.Check();
  so.tile_width = sized.width;
  so.tile_height = sized.height;
  CheckUser(so.cols >= 1 && so.cols <= 12, "--cols: expected 1 to 12 tiles per row");
  CheckUser(so.span_m > 0, "--span: expected a positive number of metres");
  CheckMinEffect(so.min_effect_m);
  go.Check();
  SetComputeThreads(1);
  const Predictor model = Predictor::Load(models[0]);
  std::vector<Predictor> loaded;
  for (size_t m = 1; m < models.size(); ++m) loaded.push_back(Predictor::Load(models[m]));
  std::vector<const Predictor*> others;
  for (const Predictor& p : loaded) others.push_back(&p);
  const std::vector<Scene> scenes = LoadScenes(data);
  std::vector<OwnEffects> own;  // with --effects, from the same pass, for the gallery's --min-effect
  if (args.count("effects")) {
    std::fprintf(stderr, "gallery: effects of every edge (modescope effects)\n");
    const ModeEffects e = MeasureModeEffects(model, scenes, EffectsOptions{}, {}, &own);
    CheckUser(e.edges > 0, "--effects: no edge of the data is in a full window");
    so.effect_labels = e.labels;
  }
  OutputFolder folder(out);  // the sheets and their index land together or not at all
  WriteGallery(model, scenes, folder.path(), go, so, others, min_agreement, own.empty() ? nullptr : &own);
  folder.Commit();
  std::fprintf(stderr, "gallery: -> %s\n", out.c_str());
  return 0;
}

}  // namespace modescope
