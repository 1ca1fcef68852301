// `inspect`: parses its options and writes the inspector page (viewer/inspector.h).
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>

#include "base/user_error.h"
#include "model/compute_threads.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/inspector.h"
#include "viewer/model_flags.h"
#include "viewer/scene_view.h"

namespace modescope {

int RunInspect(int argc, char** argv) {
  cxxopts::Options opts("modescope inspect",
                        "An interactive page of one scene that opens from disk in any browser, offline: scrub the "
                        "frames, click a pedestrian for its edges and sampled futures, hover an edge for its mode, "
                        "probabilities, distance, relative speed, scenario and TrajNet++ type; filter, zoom and pan. The "
                        "state lives in the URL.");
  InspectorOptions o;
  std::string size = "1280x720";
  std::vector<std::string> models;
  opts.add_options()
      ("data", "one trajectory file (a scene)", cxxopts::value(o.data))
      ("model", "checkpoint; several of one recipe: edges in their consensus mode, those the runs do not agree on "
                "thin and grey, the tooltip says how many agree. Without one, --predictions alone: their fans, no edges",
       cxxopts::value(models))
      ("min-agreement", "with several models: the share of runs that must agree on an edge's mode",
       cxxopts::value(o.min_agreement)->default_value("1"))
      ("background", "scene (the data file's shipped camera image) or an IMAGE (with --homography)",
       cxxopts::value(o.background))
      ("homography", "3x3 homography from world metres to --background IMAGE's pixels", cxxopts::value(o.homography))
      ("dim", "how much the photo is faded toward white, 0 .. 1", cxxopts::value(o.dim)->default_value("0.3"))
      ("size", "the view, WIDTHxHEIGHT (with a background, the height; the width follows the photo)",
       cxxopts::value(size)->default_value("1280x720"))
      ("k", "sampled futures of each window", cxxopts::value(o.k)->default_value("20"))
      ("seed", "sampling seed", cxxopts::value(o.seed)->default_value("1"))
      ("min-effect", "edges that move the agent's forecast by less than METRES are drawn thin and grey at first "
                     "(the page's slider and its every-edge toggle change it); 0: every edge in its mode",
       cxxopts::value(o.min_effect_m)->default_value("0.05"))
      ("effects", "what each edge does to its agent's forecast in its tooltip (at each window's last observed "
                  "step), and each mode's label by effect in the legend (modescope effects; about 8 s on zara1)")
      ("predictions", "another predictor's forecasts, a predictions CSV or TrajNet++ ndjson (README): its fan beside "
                      "the model's, toggled by name (give several for several fans)", cxxopts::value(o.predictions))
      ("out", "output folder (index.html and its data)", cxxopts::value(o.out))
      ("h,help", "show this help");
  AddSingleForecastFlag(opts);
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {"modescope inspect --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt "
                             "--model assets/models/zara1-v1.pt --out inspect/   (then open inspect/index.html)",
                             "modescope inspect --data ... --model ... --background scene --out inspect/",
                             "modescope inspect --data ... --model ... --predictions my-model.csv --out inspect/   (its fan beside the model's)",
                             "modescope inspect --data ... --predictions a.ndjson --predictions b.csv --out inspect/   (no model: two predictors)"}))
    return 0;
  if (!models.empty()) o.model_path = models[0];
  o.other_models.assign(models.begin() + (models.empty() ? 0 : 1), models.end());
  CheckUser(o.min_agreement > 0 && o.min_agreement <= 1, "--min-agreement: expected a share in (0, 1]");
  CheckUser(models.size() >= 2 || args.count("min-agreement") == 0, "--min-agreement: needs several --model runs");
  const ViewOptions sized = SizedView(size, o.dim, o.background, o.homography);
  o.width = sized.width;
  o.height = sized.height;
  o.single = SingleForecastOf(args);
  o.effects = args.count("effects") > 0;
  o.page_dir = AssetsDir() + "/inspector";
  SetComputeThreads(1);
  const InspectorSummary s = WriteInspector(o, [](int done, int total) {
    if (done % 200 == 0 || done == total) std::fprintf(stderr, "inspect: step %d of %d\n", done, total);
  });
  std::fprintf(stderr, "inspect: %ld frames, %ld edges, %ld windows with futures, %.1f MB -> %s/index.html\n", s.frames,
               s.edges, s.windows, s.bytes / 1e6, o.out.c_str());
  return 0;
}

}  // namespace modescope
