#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <filesystem>
#include <string_view>

#include "viewer/commands.h"

namespace modescope {

const std::vector<Command>& Commands() {
  static const std::vector<Command> table = {
      {"audit", RunAudit, "statistics and anomalies of trajectory files, splits or trees"},
      {"convert", RunConvert, "convert trajectory files between text, obsmat, csv and TrajNet++ ndjson"},
      {"train", RunTrain, "train the interaction-mode model on an ETH/UCY set"},
      {"eval", RunEval, "ADE/FDE of a model or baseline, best-of-K in both conventions"},
      {"calibrate", RunCalibrate, "sigma calibration: choose the spread of sampled futures (sigma scale) on a set's val split"},
      {"sample", RunSample, "sampled futures of the agents of one window, as JSON"},
      {"render", RunRender, "a mode overlay, edges or trajectory fan at one frame, as PNG, SVG or PDF"},
      {"calibrate-scene", RunCalibrateScene, "camera calibration: fit a camera's world-to-image homography for --background views"},
      {"video", RunVideo, "the view over a range of frames, as MP4 or AVI"},
      {"sheet", RunSheet, "a contact sheet of views at several frames, as PNG"},
      {"modes", RunModes, "per-edge modes and relation indicators for every step, as CSV or JSON lines"},
      {"stats", RunStats, "mode distribution per scenario, mode labels, transitions, per-frame shares"},
      {"agree", RunAgree, "agreement of several models' modes on the same edges (ARI, NMI, relabelling)"},
      {"effects", RunEffects, "what each mode does to the forecast: every edge held in each mode, with intervals"},
      {"rate-check", RunRateCheck, "does the social loss see the modes? rate reduction of the model's partition against random ones"},
      {"order-modes", RunOrderModes, "number a model's modes by the stated rule and store the order"},
      {"gallery", RunGallery, "per mode, the edges the model is most sure of, as contact sheets"},
      {"neighborhoods", RunNeighborhoods, "compare radius and Voronoi neighbourhood rules"},
      {"inspect", RunInspect, "an interactive page of a scene: scrub, click a pedestrian, read every edge's mode (offline)"},
      {"report", RunReport, "a self-contained HTML report of a model on a set"},
      {"info", RunInfo, "what a checkpoint is and what made it: options, training, provenance, digests"},
      {"bench", RunBench, "speed of training, sampling and rendering"},
  };
  return table;
}

size_t CommandColumnWidth() {
  size_t width = 0;
  for (const Command& c : Commands()) width = std::max(width, std::strlen(c.name));
  return width + 2;
}

std::string AssetsDir() {
  if (const char* env = std::getenv("MODESCOPE_ASSETS"); env && *env) return env;
  // Installed (cmake --install, the .deb): PREFIX/share/modescope, found from where this code was loaded
  // from, so that a staged or relocated prefix works too: PREFIX/bin/modescope, or the Python module's
  // PREFIX/lib/python3.X/dist-packages/modescope/_modescope.so.
  Dl_info info{};
  std::error_code ec;
  std::filesystem::path self;
  if (dladdr(reinterpret_cast<void*>(&AssetsDir), &info) && info.dli_fname &&
      std::string_view(info.dli_fname).find(".so") != std::string_view::npos)
    self = info.dli_fname;
  else
    self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const bool module = self.extension() == ".so";
  std::filesystem::path prefix = self.parent_path().parent_path();
  if (module) prefix = prefix.parent_path().parent_path().parent_path();
  const std::filesystem::path installed = prefix / "share" / "modescope";
  if (std::filesystem::is_directory(installed / "models", ec)) return installed.string();
  return MODESCOPE_ASSETS_DIR;  // the source tree
}

}  // namespace modescope
