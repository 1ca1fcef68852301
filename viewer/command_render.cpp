// `render`, `video` and `sheet`: the scene views written as PNG, MP4/AVI or a contact sheet.
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cxxopts.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "analysis/mode_consensus.h"
#include "base/user_error.h"
#include "model/data/predictions/predictions.h"
#include "renderer/figure_file.h"
#include "renderer/image_sink.h"
#include "renderer/video_sink.h"
#include "viewer/command_help.h"
#include "viewer/commands.h"
#include "viewer/interrupt.h"
#include "viewer/progress.h"
#include "viewer/model_flags.h"
#include "viewer/scene_flags.h"
#include "viewer/scene_view.h"

namespace modescope {
namespace {

struct ViewArgs {
  std::string data, out, agent = "all", size = "1280x720", predictions;
  std::vector<std::string> models;
  double min_agreement = 1;
  float dpi = 0;
  SceneFlags scene;
  ViewOptions view;
};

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
      ("view", "modes, edges, fan or both", cxxopts::value(a.view.view)->default_value(default_view))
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

// What a view draws from: the scene, the model, and the other runs of its recipe with how their
// modes map to the model's (empty with one --model).
struct Prepared {
  Scene scene;
  std::optional<Predictor> model;  // none: a fan of --predictions alone
  std::vector<Predictor> others;
  std::unique_ptr<SceneRuns> runs;
  std::unique_ptr<Predictions> predictions;  // --predictions: the fan's futures
};

// The viewer of a prepared view, with its runs and predictions.
const Predictor* ModelOf(const Prepared& p) { return p.model ? &*p.model : nullptr; }

void Attach(SceneViewer& viewer, const Prepared& p) {
  viewer.SetRuns(p.runs.get());
  viewer.SetPredictions(p.predictions.get());
}

// Checks and completes the view arguments; loads the scene and the models, and matches the runs.
Prepared Prepare(ViewArgs& a, const cxxopts::ParseResult& args) {
  CheckUser(!a.data.empty(), "--data FILE is required");
  CheckUser(!a.models.empty() || !a.predictions.empty(),
            "--model CKPT is required (or, for a fan of another predictor's forecasts alone, --predictions FILE)");
  CheckUser(!a.models.empty() || args.count("view") == 0 || a.view.view == "fan",
            "--view " + a.view.view + ": the edges' modes are a model's; give --model (without one, only --view fan)");
  if (a.models.empty()) a.view.view = "fan";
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
  CheckUser(a.predictions.empty() || a.view.view == "fan" || a.view.view == "both",
            "--predictions: they are drawn as a fan; give --view fan or both");
  CheckUser(a.predictions.empty() || (args.count("k") == 0 && args.count("seed") == 0),
            "--predictions: the fan is the file's samples; --k and --seed are the model's");
  CheckUser(a.predictions.empty() || args.count("single") == 0 || a.view.single == SingleForecast::kSampleMean,
            "--single: with --predictions, the bold line is sample 0 or mean (of the samples)");
  SetComputeThreads(1);
  Prepared p{LoadScene(a.data, SceneOptionsOf(a.scene)), std::nullopt, {}, nullptr, nullptr};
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

// A progress bar on a terminal; on a log file, a line per item up to 12 items, else at every quarter.
void ProgressBar(const char* what, int done, int total) {
  if (!isatty(fileno(stderr))) {
    if (ShowsProgress(done, total)) std::fprintf(stderr, "%s %d/%d\n", what, done, total);
    return;
  }
  const int width = 30, filled = total > 0 ? width * done / total : width;
  std::fprintf(stderr, "\r%s [%s%s] %d/%d", what, std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
               done, total);
  if (done == total) std::fprintf(stderr, "\n");
}

}  // namespace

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
  const Prepared p = Prepare(a, args);
  SceneViewer viewer(p.scene, ModelOf(p), a.view);
  Attach(viewer, p);
  viewer.Write(frame, a.out);
  std::cerr << "render: " << a.out << "\n";
  return 0;
}

int RunVideo(int argc, char** argv) {
  cxxopts::Options opts("modescope video", "The view at every step from --from to --to as MP4 (avc1) or AVI (MJPG).");
  ViewArgs a;
  int from = -1, to = -1;
  double fps = 10;
  AddViewFlags(opts, a, "edges");
  opts.add_options()
      ("from", "first frame id (default: the scene's first)", cxxopts::value(from))
      ("to", "last frame id (default: the scene's last)", cxxopts::value(to))
      ("fps", "frames per second of the video", cxxopts::value(fps)->default_value("10"));
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope video --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt --model assets/models/zara1-v1.pt --from 0 --to 2000 --out zara1.mp4"}))
    return 0;
  CheckUser(FigureFormatOf(a.out) == FigureFormat::kRaster, "--out: a video is .mp4 or .avi, got " + a.out);
  // From the start: a Ctrl-C while loading must not kill the process once the sink has a temporary file.
  CatchInterrupts();
  const Prepared p = Prepare(a, args);
  const Scene& scene = p.scene;
  SceneViewer viewer(p.scene, ModelOf(p), a.view);
  Attach(viewer, p);
  const ViewOptions& vo = viewer.options();
  const int width = static_cast<int>(std::lround(vo.width * vo.scale)), height = static_cast<int>(std::lround(vo.height * vo.scale));
  std::vector<int> frames;
  for (int f : viewer.BusyFrames()) {
    if ((from < 0 || f >= from) && (to < 0 || f <= to)) frames.push_back(f);
  }
  CheckUser(!frames.empty(), "--from/--to: no frame with pedestrians in that range of " + scene.name);
  VideoSink sink(a.out, fps, width, height);
  for (size_t i = 0; i < frames.size(); ++i) {
    // The sink's destructor removes the unfinished file.
    CheckUser(!Interrupted(), "video: interrupted at frame " + std::to_string(i + 1) + " of " +
                                  std::to_string(frames.size()) + "; nothing written");
    sink.Write(viewer.Render(frames[i], /*strict=*/false));
    ProgressBar("video", static_cast<int>(i + 1), static_cast<int>(frames.size()));
  }
  sink.Close();
  std::cerr << "video: " << frames.size() << " frames -> " << a.out << "\n";
  return 0;
}

int RunSheet(int argc, char** argv) {
  cxxopts::Options opts("modescope sheet", "A contact sheet: the view at N frames (or the given ones) in one PNG grid.");
  ViewArgs a;
  std::string frames_text;
  int count = 6, cols = 3;
  AddViewFlags(opts, a, "modes");
  opts.add_options()
      ("frames", "comma-separated frame ids (default: --count frames spread over the scene)", cxxopts::value(frames_text))
      ("count", "number of frames when --frames is not given", cxxopts::value(count)->default_value("6"))
      ("cols", "tiles per row", cxxopts::value(cols)->default_value("3"));
  auto args = opts.parse(argc, argv);
  if (HelpShown(opts, args, {
                     "modescope sheet --data assets/data/eth_ucy/zara1/test/crowds_zara01.txt --model assets/models/zara1-v1.pt --view edges --count 6 --size 640x360 --out sheet.png"}))
    return 0;
  CheckUser(cols >= 1 && count >= 1, "--cols/--count: expected positive numbers");
  CheckUser(FigureFormatOf(a.out) == FigureFormat::kRaster,
            "--out: a contact sheet is an image (.png); for SVG or PDF write single views with `modescope render`");
  const Prepared p = Prepare(a, args);
  SceneViewer viewer(p.scene, ModelOf(p), a.view);
  Attach(viewer, p);
  std::vector<int> frames;
  if (!frames_text.empty()) {
    std::stringstream ss(frames_text);
    for (std::string item; std::getline(ss, item, ',');) {
      try {
        frames.push_back(std::stoi(item));
      } catch (const std::exception&) {
        throw UserError("--frames: expected comma-separated frame ids, got \"" + item + "\"");
      }
    }
  } else {
    const auto busy = viewer.BusyFrames();
    for (int i = 0; i < count; ++i) frames.push_back(busy[(2 * i + 1) * busy.size() / (2 * count)]);
  }
  const int rows = (static_cast<int>(frames.size()) + cols - 1) / cols;
  const int tw = static_cast<int>(std::lround(viewer.options().width * viewer.options().scale));
  const int th = static_cast<int>(std::lround(viewer.options().height * viewer.options().scale));
  CheckUser(static_cast<long>(tw) * cols <= 3840 * 4 && static_cast<long>(th) * rows <= 2160 * 8,
            "--size/--cols: the sheet would be too large");
  Image sheet(tw * cols, th * rows);
  std::fill(sheet.rgba.begin(), sheet.rgba.end(), 255);
  for (size_t i = 0; i < frames.size(); ++i) {
    const Image tile = viewer.Render(frames[i]);
    const int x0 = static_cast<int>(i % cols) * tw, y0 = static_cast<int>(i / cols) * th;
    for (int y = 0; y < th; ++y) std::copy_n(tile.Pixel(0, y), tw * 4, sheet.Pixel(x0, y0 + y));
    ProgressBar("sheet", static_cast<int>(i + 1), static_cast<int>(frames.size()));
  }
  WriteImage(a.out, sheet);
  std::cerr << "sheet: " << frames.size() << " tiles -> " << a.out << "\n";
  return 0;
}

}  // namespace modescope
