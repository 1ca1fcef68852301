#pragma once
// The views of a scene at a frame (paper Fig. 6 and trajectory fans), drawn
// with the renderer from the model's per-edge modes and sampled futures.
#include <memory>
#include <string>
#include <vector>

#include "analysis/frame_content.h"
#include "analysis/neighborhood.h"
#include "base/name_table.h"
#include "model/data/predictions/predictions.h"
#include "model/predictor.h"
#include "model/data/scene.h"
#include "renderer/camera/camera.h"
#include "renderer/canvas.h"
#include "renderer/raster_canvas.h"
#include "viewer/scene_camera.h"

namespace modescope {

// What a view draws: the edges coloured by mode ("modes" and "edges" alike), the sampled futures'
// fan, or both.
enum class View { kModes, kEdges, kFan, kBoth };
inline constexpr std::array<const char*, 4> kViewNames = {"modes", "edges", "fan", "both"};
inline const char* Name(View v) { return kViewNames[static_cast<int>(v)]; }

struct ViewOptions {
  View view = View::kModes;
  int agent = -1;              // pedestrian id; -1: all agents
  int k = 20;                  // sampled futures in fans
  SingleForecast single = kDefaultSingleForecast;  // the fan's thick line
  int width = 1280, height = 720;
  uint64_t seed = 1;
  int trail_steps = 8;         // past steps drawn behind each pedestrian
  double follow_m = 0;         // > 0: the camera follows `agent`, this many metres across the smaller side
  bool cells = false;          // Voronoi cells of the pedestrians under the overlay
  int highlight = -1;          // pedestrian id ringed in dark ink (e.g. the neighbour of a gallery edge); -1: none
  std::string neighborhood;    // edges drawn: radius:R, all, voronoi, voronoi+radius:R; empty: the model's rule
  std::vector<std::string> mode_names = {"mode 1", "mode 2", "mode 3"};
  // Edges whose own effect on the agent's forecast (analysis/mode_effects.h) is under this many
  // metres are drawn thin and grey, "does nothing"; edges with no window to measure it, dashed.
  // 0: every edge in its mode, nothing measured.
  double min_effect_m = 0;
  // Camera image under the view: "scene" (the shipped camera of the data file) or an
  // image path with `homography`; empty: the plain top view with a 1 m grid.
  std::string background, homography;
  float dim = 0.3f;    // how much the photo is faded toward white (0 none .. 1 white)
  float scale = 1.0f;  // raster outputs: pixels per view pixel (print resolution)
  bool size_from_image = false;  // with a background: keep `height`, width from the photo's aspect
  // Parses "1280x720" into width and height; throws UserError naming --size.
  void ParseSize(const std::string& text);
  void Check() const;
  bool DrawsEdges() const { return view != View::kFan; }
  bool DrawsFan() const { return view == View::kFan || view == View::kBoth; }
};

// The paper's colours: mode 1 green, mode 2 magenta, mode 3 orange (then more for G > 3).
Color ModeColor(int mode);

// The view options of a --size flag (WIDTHxHEIGHT) over a photo (--background, --homography, --dim),
// checked: what the gallery's tiles and the inspector's page take their size from.
ViewOptions SizedView(const std::string& size, float dim, const std::string& background, const std::string& homography);

class SceneViewer {
 public:
  SceneViewer(const Scene& scene, const Predictor& model, const ViewOptions& options);
  // With no model (null): the pedestrians, their trails and a fan of another predictor's forecasts
  // (SetPredictions, before the first frame); views modes, edges and both are a UserError.
  SceneViewer(const Scene& scene, const Predictor* model, const ViewOptions& options);
  ~SceneViewer();

  // What the view at `frame` shows (analysis/frame_content.h), computed once: strict, a
  // frame with no window for the fan or an agent absent at the frame is an error
  // (UserError); otherwise those parts are left out (videos run through such frames).
  FrameContent Compute(int frame, bool strict = true) const;
  // Draws computed content onto any canvas of the view's size; computes nothing.
  void Draw(const FrameContent& content, Canvas& canvas);
  // The view as pixels (width*scale x height*scale).
  Image Render(int frame, bool strict = true);
  Image Render(const FrameContent& content);
  // The view written to `path`: .svg or .pdf as vector graphics, else an image.
  void Write(int frame, const std::string& path);

  const Camera& camera() const { return camera_; }
  // The camera image under the view, null for a top view.
  const Backdrop* backdrop() const { return backdrop_.get(); }
  // The options in use (the size completed from the photo with size_from_image).
  const ViewOptions& options() const { return o_; }

  // Other runs of the model's recipe (analysis/mode_consensus.h; outlives the viewer): edges in their
  // consensus mode, those agreed by fewer than runs->min_agreement of the runs thin and grey.
  void SetRuns(const SceneRuns* runs) { runs_ = runs; }
  // Another predictor's forecasts (outlives the viewer): the fan draws them instead of the model's samples.
  void SetPredictions(const Predictions* predictions) { predictions_ = predictions; }

  // Frames (ids) of the scene at which someone is present.
  std::vector<int> BusyFrames() const;

 private:
  void DrawBackground(Canvas& c, int frame);
  void DrawScaleBar(Canvas& c);
  // Edges drawn as doing nothing and with no effect measured (--min-effect), for the legend.
  struct EdgeCounts {
    bool measured = false;  // the frame's effects were computed (a model with discrete modes)
    int nothing = 0, unknown = 0;
  };
  void DrawLegend(Canvas& c, bool modes, bool fan, const EdgeCounts& counts);
  void DrawCells(Canvas& c, const std::vector<Eigen::Vector2d>& pos_m);
  // Image points of a world path, cut at the first point behind the camera.
  std::vector<Vec2> Path(const std::vector<Eigen::Vector2f>& world_m) const;
  const Scene& scene_;
  const Predictor* model_;  // null: no model (views of predictions alone)
  WindowOptions window_;    // the model's windows, else the data's default 8 + 12 steps
  ViewOptions o_;
  std::unique_ptr<Neighborhood> rule_;  // null: the model's own rule
  std::unique_ptr<Backdrop> backdrop_;  // null: top view
  Eigen::Vector2f lo_m_, hi_m_;         // the scene's extent
  Camera base_camera_;                  // the whole scene (or photo)
  Camera camera_;                       // this frame's (following the agent)
  std::unique_ptr<RasterCanvas> canvas_;
  const SceneRuns* runs_ = nullptr;
  const Predictions* predictions_ = nullptr;
};

}  // namespace modescope
