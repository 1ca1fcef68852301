#include "viewer/view_flags.h"

#include <cstdio>

#include "base/user_error.h"
#include "model/compute_threads.h"
#include "viewer/model_flags.h"

namespace modescope {

void AddViewFlags(cxxopts::Options& opts, ViewArgs& a, const char* default_view) {
  opts.add_options()
      ("data", "trajectory file", cxxopts::value(a.data))
      ("model", "checkpoint; several of one recipe (--model A --model B ...): edges in their consensus mode, "
                "modes relabelled to the first run's (docs/MODES.md)", cxxopts::value(a.models))
      ("min-agreement", "with several models: edges agreed by fewer than this share of the runs are drawn thin and grey",
       cxxopts::value(a.min_agreement)->default_value("1"))
      ("predictions", "the fan from another predictor's forecasts, a predictions CSV (scene,obs_frame,agent,sample,"
                      "frame,x,y; README) or TrajNet++ ndjson, instead of the model's samples; the model still "
                      "gives the edges. Without --model: the fan of the predictions alone",
       cxxopts::value(a.predictions))
      ("agent", "pedestrian id, or all", cxxopts::value(a.agent)->default_value("all"))
      ("view", "modes, edges, fan or both", cxxopts::value(a.view_name)->default_value(default_view))
      ("k", "sampled futures in fans", cxxopts::value(a.view.k)->default_value("20"))
      ("size", "WIDTHxHEIGHT in pixels", cxxopts::value(a.size)->default_value("1280x720"))
      ("seed", "sampling seed", cxxopts::value(a.view.seed)->default_value("1"))
      ("follow", "the camera follows --agent, METRES across the smaller image side", cxxopts::value(a.view.follow_m))
      ("cells", "draw the Voronoi cells of the pedestrians under the overlay", cxxopts::value(a.view.cells))
      ("neighborhood", "edges drawn: radius:METRES, all, voronoi or voronoi+radius:METRES (default: the model's)",
       cxxopts::value(a.view.neighborhood))
      ("min-effect", "edges that move the agent's forecast by less than METRES (each edge as modelled against its "
                     "neighbour left out, docs/MODES.md) are drawn thin and grey, edges with no full window to measure "
                     "it dashed; 0 draws every edge in its mode",
       cxxopts::value(a.view.min_effect_m)->default_value("0.05"))
      ("background", "camera image under the view: scene (the shipped camera of --data) or an IMAGE file "
       "(with --homography)", cxxopts::value(a.view.background))
      ("homography", "3x3 homography from world metres to --background IMAGE's pixels", cxxopts::value(a.view.homography))
      ("dim", "how much the photo is faded toward white, 0 .. 1", cxxopts::value(a.view.dim)->default_value("0.3"))
      ("scale", "raster output at this many pixels per view pixel (print resolution)",
       cxxopts::value(a.view.scale)->default_value("1"))
      ("dpi", "raster output at DPI for a view pixel of one point (same as --scale DPI/72)", cxxopts::value(a.dpi))
      ("out", "output file", cxxopts::value(a.out))
      ("h,help", "show this help");
  AddSingleForecastFlag(opts);
  AddSceneFlags(opts, a.scene, "data-fps");
}

PreparedView PrepareView(ViewArgs& a, const cxxopts::ParseResult& args) {
  CheckUser(!a.data.empty(), "--data FILE is required");
  CheckUser(!a.models.empty() || !a.predictions.empty(),
            "--model CKPT is required (or, for a fan of another predictor's forecasts alone, --predictions FILE)");
  a.view.view = ParseName<View>(kViewNames, a.view_name, "--view");
  CheckUser(!a.models.empty() || args.count("view") == 0 || a.view.view == View::kFan,
            "--view " + a.view_name + ": the edges' modes are a model's; give --model (without one, only --view fan)");
  if (a.models.empty()) a.view.view = View::kFan;
  CheckUser(a.min_agreement > 0 && a.min_agreement <= 1, "--min-agreement: expected a share in (0, 1]");
  CheckUser(a.models.size() >= 2 || args.count("min-agreement") == 0, "--min-agreement: needs several --model runs");
  CheckUser(!a.out.empty(), "--out FILE is required");
  a.view.ParseSize(a.size);
  a.view.single = SingleForecastOf(args);
  // On a photo the view keeps the photo's aspect unless --size says otherwise.
  a.view.size_from_image = !a.view.background.empty() && args.count("size") == 0;
  if (args.count("dpi")) {
    CheckUser(args.count("scale") == 0, "--dpi: give --dpi or --scale, not both");
    CheckUser(a.dpi >= 18 && a.dpi <= 576, "--dpi: expected 18 .. 576");
    a.view.scale = a.dpi / 72.0f;
  }
  if (a.agent != "all") {
    try {
      size_t used = 0;
      a.view.agent = std::stoi(a.agent, &used);
      if (used != a.agent.size() || a.view.agent < 0) throw std::invalid_argument(a.agent);
    } catch (const std::exception&) {
      throw UserError("--agent: expected a pedestrian id or all, got \"" + a.agent + "\"");
    }
  }
  a.view.Check();
  CheckUser(a.predictions.empty() || a.view.DrawsFan(),
            "--predictions: they are drawn as a fan; give --view fan or both");
  CheckUser(a.predictions.empty() || (args.count("k") == 0 && args.count("seed") == 0),
            "--predictions: the fan is the file's samples; --k and --seed are the model's");
  CheckUser(a.predictions.empty() || args.count("single") == 0 || a.view.single == SingleForecast::kSampleMean,
            "--single: with --predictions, the bold line is sample 0 or mean (of the samples)");
  SetComputeThreads(1);
  PreparedView p{LoadScene(a.data, SceneOptionsOf(a.scene)), std::nullopt, {}, nullptr, nullptr};
  if (!a.models.empty()) p.model = Predictor::Load(a.models[0]);
  if (!a.predictions.empty()) p.predictions = std::make_unique<Predictions>(ReadPredictions(a.predictions));
  if (a.models.size() >= 2) {
    std::vector<const Predictor*> others;
    for (size_t m = 1; m < a.models.size(); ++m) p.others.push_back(Predictor::Load(a.models[m]));
    for (const Predictor& o : p.others) others.push_back(&o);
    const std::unique_ptr<Neighborhood> rule =
        a.view.neighborhood.empty() ? nullptr : std::make_unique<Neighborhood>(Neighborhood::Parse(a.view.neighborhood));
    p.runs = std::make_unique<SceneRuns>(MatchRuns(p.scene, *p.model, others, rule.get(), a.min_agreement));
    std::fprintf(stderr, "consensus of %zu runs on %s: mean agreement %.3f\n", a.models.size(), p.scene.name.c_str(),
                 p.runs->mean_agreement);
  }
  return p;
}

void AttachView(SceneViewer& viewer, const PreparedView& p) {
  viewer.SetRuns(p.runs.get());
  viewer.SetPredictions(p.predictions.get());
}

}  // namespace modescope
