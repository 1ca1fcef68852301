#include "analysis/frame_content.h"

#include <algorithm>

#include "analysis/mode_consensus.h"
#include "analysis/mode_effects.h"
#include "base/user_error.h"
#include "model/data/predictions/predictions.h"

namespace modescope {

FrameContent ComputeFrame(const Scene& scene, const Predictor& model, int frame, const FrameRequest& r) {
  return ComputeFrame(scene, &model, frame, r);
}

FrameContent ComputeFrame(const Scene& scene, const Predictor* model, int frame, const FrameRequest& r) {
  CheckUser(model || !r.edges, "edges: their modes are a model's; give --model (without one, only a fan of --predictions)");
  CheckUser(model || !r.fan || r.predictions, "fan: without --model the fan's futures come from --predictions FILE");
  CheckUser((frame - scene.first_frame) % scene.options.frame_step == 0 && frame >= scene.first_frame,
            "--frame: " + std::to_string(frame) + " is not on the frame grid of " + scene.name);
  FrameContent c;
  c.frame = frame;
  c.step = (frame - scene.first_frame) / scene.options.frame_step;
  CheckUser(!r.strict || (c.step < scene.num_steps && !scene.present[c.step].empty()),
            "--frame: nobody is present in " + scene.name + " at frame " + std::to_string(frame));
  if (r.edges && r.runs && c.step < scene.num_steps)
    c.modes = ConsensusModesAtStep(*model, *r.runs, scene, c.step, r.rule, &c.agreement);
  else
    c.modes = r.edges ? ModesAtStep(*model, scene, c.step, r.rule) : PedestriansAtStep(scene, c.step);
  c.modes.frame = frame;
  if (r.edges && r.effects && HasEdgeEffects(*model)) c.effect_m = EdgeEffectsAtFrame(*model, scene, frame, c.modes);
  c.agent = r.agent >= 0 ? c.modes.IndexOf(r.agent) : -1;
  CheckUser(!r.strict || r.agent < 0 || c.agent >= 0,
            "--agent: pedestrian " + std::to_string(r.agent) + " is not present in " + scene.name + " at frame " +
                std::to_string(frame));
  if (c.step < scene.num_steps) {
    for (const Presence& p : scene.present[c.step]) {
      const Track& t = scene.tracks[p.track];
      std::vector<Eigen::Vector2f> trail;
      for (int j = std::max(0, p.index - r.trail_steps); j <= p.index; ++j) trail.push_back(t.pos_m[j].cast<float>());
      c.trails.push_back(std::move(trail));
    }
  }
  if (r.fan) {
    WindowOptions w = model ? model->Options().window : WindowOptions{};
    w.min_agents = 1;
    FanContent fan;
    bool have_window = true;
    try {
      fan.window = WindowEndingObservationAt(scene, frame, w);
    } catch (const UserError&) {
      if (r.strict) throw;
      have_window = false;
    }
    if (have_window && r.predictions) {
      std::optional<Futures> f = PredictionsOfWindow(*r.predictions, fan.window, w.obs_steps, w.pred_steps,
                                                      r.single == SingleForecast::kSampleMean);
      CheckUser(f || !r.strict, r.predictions->path + ": no predictions for the window of " + scene.name +
                                    " ending its observation at frame " + std::to_string(frame));
      if (f) {
        fan.futures = std::move(*f);
        c.fan = std::move(fan);
      }
    } else if (have_window) {
      fan.futures = model->Sample({&fan.window}, r.k, r.seed, {}, r.single)[0];
      c.fan = std::move(fan);
    }
  }
  return c;
}

}  // namespace modescope
