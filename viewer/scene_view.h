#pragma once
// The views of a scene at a frame (paper Fig. 6 and trajectory fans), drawn
// with the renderer from the model's per-edge modes and sampled futures.
#include <memory>
#include <string>
#include <vector>

#include "analysis/neighborhood.h"
#include "model/predictor.h"
#include "model/scene.h"
#include "renderer/camera.h"
#include "renderer/canvas.h"

namespace modescope {

struct ViewOptions {
  std::string view = "modes";  // modes | edges | fan | both
  int agent = -1;              // pedestrian id; -1: all agents
  int k = 20;                  // sampled futures in fans
  int width = 1280, height = 720;
  uint64_t seed = 1;
  int trail_steps = 8;         // past steps drawn behind each pedestrian
  double follow_m = 0;         // > 0: the camera follows `agent`, this many metres across the smaller side
  bool cells = false;          // Voronoi cells of the pedestrians under the overlay
  int highlight = -1;          // pedestrian id ringed in dark ink (e.g. the neighbour of a gallery edge); -1: none
  std::string neighborhood;    // edges drawn: radius:R, all, voronoi, voronoi+radius:R; empty: the model's rule
  std::vector<std::string> mode_names = {"mode 1", "mode 2", "mode 3"};
  // Parses "1280x720" into width and height; throws UserError naming --size.
  void ParseSize(const std::string& text);
  void Check() const;
};

// The paper's colours: mode 1 green, mode 2 magenta, mode 3 orange (then more for G > 3).
Color ModeColor(int mode);

class SceneViewer {
 public:
  SceneViewer(const Scene& scene, const Predictor& model, const ViewOptions& options);
  ~SceneViewer();

  // Renders the view at `frame`. strict: a frame with no window for the fan, or
  // an agent absent at the frame, is an error (UserError); otherwise those
  // layers are left out (videos run through such frames).
  Image Render(int frame, bool strict = true);

  const Camera& camera() const { return camera_; }

  // Frames (ids) of the scene at which someone is present.
  std::vector<int> BusyFrames() const;

 private:
  void DrawBackground(int frame);
  void DrawLegend(bool modes, bool fan);
  void DrawCells(const std::vector<Eigen::Vector2d>& pos_m);
  const Scene& scene_;
  const Predictor& model_;
  ViewOptions o_;
  std::unique_ptr<Neighborhood> rule_;  // null: the model's own rule
  Camera camera_;
  std::unique_ptr<Canvas> canvas_;
};

}  // namespace modescope
