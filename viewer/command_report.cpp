// `report`: parses its options and writes the report (viewer/report.h).
#include <cxxopts.hpp>

#include "base/user_error.h"
#include "model/compute_threads.h"
#include "model/predictor.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/report.h"

namespace modescope {

int RunReport(int argc, char** argv) {
  cxxopts::Options opts("modescope report", "A self-contained HTML report of a model on a set's test split.");
  ReportOptions o;
  std::string set = "zara1", data_root = AssetsDir() + "/data/eth_ucy";
  opts.add_options()
      ("model", "checkpoint", cxxopts::value(o.model_path))
      ("set", "eth, hotel, univ, zara1 or zara2", cxxopts::value(set)->default_value("zara1"))
      ("out", "output folder (index.html and its figures)", cxxopts::value(o.out))
      ("k", "samples for ADE/FDE and fans", cxxopts::value(o.k)->default_value("20"))
      ("views", "high-interaction frames to show", cxxopts::value(o.views)->default_value("4"))
      ("seed", "sampling seed", cxxopts::value(o.seed)->default_value("1"))
      ("data-root", "folder holding the sets", cxxopts::value(data_root))
      ("background", "scene: views, gallery and video on the set's shipped camera image", cxxopts::value(o.background))
      ("dim", "how much the photo is faded toward white, 0 .. 1", cxxopts::value(o.dim)->default_value("0.3"))
      ("min-effect", "edges that move the agent's forecast by less than METRES: thin and grey in the views, left out "
                     "of the gallery, and the statistics also on the edges that matter beside all edges; 0: every edge alike",
       cxxopts::value(o.min_effect_m)->default_value("0.05"))
      ("consensus-model", "a run of one recipe for the section \"What the seeds agree on\" (give two or more, "
                          "e.g. assets/models/study/zara1-cv-rollout-single-s{1,2,3}.pt)", cxxopts::value(o.consensus_models))
      ("predictions", "another predictor's forecasts on the set's test split, a predictions CSV or TrajNet++ ndjson "
                      "(README): a row of the accuracy table (give several for several rows)",
       cxxopts::value(o.predictions))
      ("h,help", "show this help");
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {"modescope report --model assets/models/zara1-v1.pt --set zara1 --out report/",
                             "modescope report --model assets/models/zara1-v1.pt --set zara1 --background scene --out report/",
                             "modescope report --model assets/models/zara1-v1.pt --set zara1 --predictions my-model.csv --out report/"}))
    return 0;
  CheckUser(o.consensus_models.size() != 1, "--consensus-model: give two or more runs (or none)");
  o.set_name = set;
  o.test_dir = data_root + "/" + set + "/test";
  o.inspector_page_dir = AssetsDir() + "/inspector";
  SetComputeThreads(1);
  WriteReport(o);
  return 0;
}

}  // namespace modescope
