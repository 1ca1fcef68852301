#pragma once
// The mode gallery (paper Fig. 6 chosen by the data): one contact sheet per mode.
#include <string>
#include <vector>

#include "analysis/mode_effects.h"
#include "analysis/mode_gallery.h"
#include "model/predictor.h"
#include "model/data/scene.h"

namespace modescope {

struct GallerySheetOptions {
  int tile_width = 480, tile_height = 320;
  int cols = 4;
  double span_m = 10;  // metres across the tile's smaller side, centred on the agent
  std::string background, homography;  // as ViewOptions: tiles on the camera image
  float dim = 0.3f;
  // Per mode, what it does to the forecast (the labels by effect, analysis/mode_effects.h): a title
  // strip on each sheet and a field of each edge in gallery.json. Empty: no title.
  std::vector<std::string> effect_labels;
  // Only edges whose own effect on the agent's forecast (the modes table's effect_m) is at least
  // this many metres are candidates, and the tiles draw the weaker edges thin and grey; 0: every edge.
  double min_effect_m = 0;
};

// What is written under a tile: scenario, distance, relative speed, probability (and the effect, when measured).
std::string GalleryCaption(const GalleryEdge& e);

// Writes DIR/modeN.png for every mode with edges and DIR/gallery.json; returns the sheets' paths.
// With `others` (runs of the model's recipe, analysis/mode_consensus.h), each edge is in its
// consensus mode and only the edges at least `min_agreement` of the runs agree on are candidates.
// `own`: each scene's own effects, already measured (MeasureModeEffects), in scene order; null: measured here.
std::vector<std::string> WriteGallery(const Predictor& model, const std::vector<Scene>& scenes, const std::string& dir,
                                      const GalleryOptions& go, const GallerySheetOptions& so,
                                      const std::vector<const Predictor*>& others = {}, double min_agreement = 1,
                                      const std::vector<OwnEffects>* own = nullptr);

// `gallery` as one job: the runs, the data, the output folder and the sheets' options.
struct GalleryJob {
  std::vector<std::string> models;  // the first is the model; the others runs of its recipe
  std::string data, out, size = "480x320";  // size: WIDTHxHEIGHT of a tile
  double min_agreement = 1;
  bool effects = false;  // title each sheet with its mode's label by effect
  bool min_agreement_given = false;
  GalleryOptions go;
  GallerySheetOptions so;
  // Checks every option (the CLI's names) and completes so's tile size from `size`.
  void Check();
};

// Loads the models and scenes, measures the effects when asked, and writes the gallery into
// job.out whole (a folder that lands complete or not at all).
void MakeGallery(GalleryJob job);

}  // namespace modescope
