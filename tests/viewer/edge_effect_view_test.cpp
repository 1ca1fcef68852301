// --min-effect in the views: edges under the threshold grey, unmeasured ones in their mode (dashed),
// and a model whose edges add nothing draws every measured edge as doing nothing.
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/frame_content.h"
#include "analysis/frame_modes.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_table.h"
#include "model/internal/predictor_impl.h"
#include "tests/viewer/synthetic_scene.h"
#include "viewer/scene_view.h"

using namespace modescope;

using test::Near;
using test::SyntheticScene;

namespace {

// The colour of pedestrian `ped`'s disc in the mode view of agent 1 at `frame`.
const std::uint8_t* NeighbourDisc(SceneViewer& viewer, const Image& img, const Scene& scene, int frame, int ped) {
  const FrameModes fm = PedestriansAtStep(scene, frame / 10);
  const Eigen::Vector2f p = viewer.camera().ToPixel(fm.pos_m[fm.IndexOf(ped)].cast<float>());
  return img.Pixel(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
}

Image ModeView(const Scene& scene, const Predictor& model, double min_effect, int frame, SceneViewer** keep = nullptr) {
  ViewOptions o;
  o.view = View::kModes;
  o.agent = 1;
  o.width = 640;
  o.height = 480;
  o.min_effect_m = min_effect;
  static std::unique_ptr<SceneViewer> viewer;
  viewer = std::make_unique<SceneViewer>(scene, model, o);
  if (keep) *keep = viewer.get();
  return viewer->Render(frame);
}

}  // namespace

TEST_CASE("Views: --min-effect draws the edges under it as doing nothing; unmeasured ones keep their mode", "[viewer]") {
  const Scene scene = SyntheticScene();
  const Predictor model(ModelOptions{}, 3);
  const int frame = 100;  // step 10: a window of 8 + 12 steps ends its observation here; 3 is 1's one neighbour
  const FrameModes fm = ModesAtStep(model, scene, 10);
  int mode = -1;
  for (const EdgeMode& e : fm.edges)
    if (fm.ped_ids[e.agent] == 1) mode = e.mode;
  REQUIRE(mode >= 0);
  // The edge's own effect, as the modes table has it.
  const std::vector<double> effect = EdgeEffectsAtFrame(model, scene, frame, fm);
  double own = -1;
  for (size_t i = 0; i < fm.edges.size(); ++i)
    if (fm.ped_ids[fm.edges[i].agent] == 1) own = effect[i];
  REQUIRE(own > 1e-4);
  SceneViewer* v = nullptr;
  Image img = ModeView(scene, model, 0, frame, &v);
  CHECK(Near(NeighbourDisc(*v, img, scene, frame, 3), ModeColor(mode)));
  img = ModeView(scene, model, own * 0.99, frame, &v);  // just under the effect: it matters
  CHECK(Near(NeighbourDisc(*v, img, scene, frame, 3), ModeColor(mode)));
  img = ModeView(scene, model, own * 1.01, frame, &v);  // just over: it does nothing, its neighbour grey
  CHECK(Near(NeighbourDisc(*v, img, scene, frame, 3), Color::Rgb(150, 150, 150)));
  // Step 3: no window of the model's length ends here (7 observed steps before it are needed):
  // the effect is unknown, and the edge keeps its mode whatever the threshold.
  const FrameModes early = ModesAtStep(model, scene, 3);
  for (double m : EdgeEffectsAtFrame(model, scene, 30, early)) CHECK(std::isnan(m));
  img = ModeView(scene, model, 100, 30, &v);
  int early_mode = -1;
  for (const EdgeMode& e : early.edges)
    if (early.ped_ids[e.agent] == 1) early_mode = e.mode;
  REQUIRE(early_mode >= 0);
  CHECK(Near(NeighbourDisc(*v, img, scene, 30, 3), ModeColor(early_mode)));
}

TEST_CASE("Views: a model whose edges add nothing: every effect_m is 0, every measured edge does nothing", "[viewer]") {
  const Scene scene = SyntheticScene();
  Predictor model(ModelOptions{}, 3);
  {
    // FC(G -> R) of a one-hot mode g is its weight column plus the bias: zero it for every mode.
    torch::NoGradGuard no_grad;
    auto params = ImplOf(model).net->named_parameters();
    auto weight = params["pattern_embed.weight"], bias = params["pattern_embed.bias"];
    for (int g = 0; g < model.Options().modes; ++g) weight.select(1, g).copy_(-bias);
  }
  long measured = 0;
  const OwnEffects own = OwnEffectsOfScene(model, scene);
  ForEachModeRow(model, scene, nullptr, RelationOptions{}, [&](const ModeRow& r) {
    const double e = own.At(r.step, r.agent, r.neighbor);
    if (std::isnan(e)) return;
    ++measured;
    CHECK(e < 1e-5);  // float precision
  });
  CHECK(measured > 20);
  SceneViewer* v = nullptr;
  const Image img = ModeView(scene, model, 0.05, 100, &v);
  CHECK(Near(NeighbourDisc(*v, img, scene, 100, 3), Color::Rgb(150, 150, 150)));
  // Every measured edge of the frame is counted as doing nothing.
  const FrameModes fm = ModesAtStep(model, scene, 10);
  for (double m : EdgeEffectsAtFrame(model, scene, 100, fm)) CHECK(m < 1e-5);
}
