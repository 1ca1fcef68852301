// The model: Model(path) with sample, single, sample_windows, modes and info (model/predictor.h,
// model/evaluate.h; the modes table is analysis/mode_table.h's, the rows `modescope modes` writes).
#include <pybind11/stl.h>

#include <memory>

#include "analysis/interaction_types.h"
#include "analysis/mode_effects.h"
#include "analysis/mode_table.h"
#include "model/evaluate.h"
#include "model/predictor.h"
#include "python/bindings.h"

namespace modescope::python {
namespace {

// Futures' [k][agent][step][xy] as (agents, K, steps, 2).
py::array_t<float> AgentsFirst(const Futures& f) {
  py::array_t<float> a({f.agents, f.k, f.pred_steps, 2});
  auto out = a.mutable_unchecked<4>();
  for (int s = 0; s < f.k; ++s)
    for (int ag = 0; ag < f.agents; ++ag)
      for (int t = 0; t < f.pred_steps; ++t)
        for (int xy = 0; xy < 2; ++xy) out(ag, s, t, xy) = f.At(s, ag, t, xy);
  return a;
}

Futures SampleOne(const Predictor& model, const Window& w, int k, uint64_t seed, const std::string& single) {
  CheckUser(k >= 1, "k: expected at least 1 sample, got " + std::to_string(k));
  py::gil_scoped_release free;
  return model.Sample({&w}, k, seed, {}, ParseSingleForecast(single))[0];
}

// The modes table of `data` as columns named as `modescope modes` names its CSV's.
py::dict ModeColumns(const std::string& model_path, const std::string& data, const std::string& neighborhood) {
  ModeSource source;
  source.model_path = model_path;
  source.neighborhood = neighborhood;
  int modes = 0;
  std::vector<std::string> scene, direction, position, approach, scenario, interaction;
  std::vector<int> step, frame, agent, neighbor, mode;
  std::vector<std::vector<float>> probs;
  std::vector<double> distance, rel_speed, effect;
  {
    py::gil_scoped_release free;
    StreamModeRows(
        data, source, RelationOptions{}, SceneOptions{}, [&](int g) { modes = g; probs.assign(g, {}); },
        [&](const ModeRow& r) {
          scene.push_back(r.scene);
          step.push_back(r.step);
          frame.push_back(r.frame);
          agent.push_back(r.agent);
          neighbor.push_back(r.neighbor);
          for (int g = 0; g < modes; ++g) probs[g].push_back(r.probs[g]);
          mode.push_back(r.mode + 1);
          distance.push_back(r.rel.distance_m);
          rel_speed.push_back(r.rel.rel_speed_mps);
          direction.push_back(Name(r.rel.direction));
          position.push_back(Name(r.rel.position));
          approach.push_back(r.rel.approaching ? "approaching" : "receding");
          scenario.push_back(Name(r.rel.scenario));
          interaction.push_back(r.interaction >= 0 ? Name(static_cast<InteractionType>(r.interaction)) : "-");
          effect.push_back(r.effect_m);  // NaN where the CSV is blank
        });
  }
  py::dict d;
  d["scene"] = scene;
  d["step"] = Column(step);
  d["frame"] = Column(frame);
  d["agent"] = Column(agent);
  d["neighbor"] = Column(neighbor);
  for (int g = 0; g < modes; ++g) d[py::str("p" + std::to_string(g + 1))] = Column(probs[g]);
  d["mode"] = Column(mode);
  d["distance_m"] = Column(distance);
  d["rel_speed_mps"] = Column(rel_speed);
  d["direction"] = direction;
  d["position"] = position;
  d["approach"] = approach;
  d["scenario"] = scenario;
  d["interaction"] = interaction;
  d["effect_m"] = Column(effect);
  return d;
}

// Every edge's effects (`modescope effects`'s effects.csv) as columns of the same names: per
// counterfactual (mode1..modeG, own) its final, path, away, along and side effect in metres (NaN
// where the CSV leaves a cell empty: along and side of a standing agent).
py::dict EffectColumns(const Predictor& model, const std::string& data) {
  const int modes = model.Options().modes;
  std::vector<std::string> scene, scenario, interaction;
  std::vector<int> frame, agent, neighbor, mode;
  const char* const parts[] = {"final_m", "path_m", "away_m", "along_m", "side_m"};
  std::vector<std::vector<double>> effect((modes + 1) * 5);
  {
    py::gil_scoped_release free;
    const std::vector<Scene> scenes = LoadScenes(data);
    ForEachEffectRow(model, scenes, EffectsOptions{}, [&](const EffectRow& r) {
      scene.push_back(r.scene);
      frame.push_back(r.frame);
      agent.push_back(r.agent);
      neighbor.push_back(r.neighbor);
      mode.push_back(r.mode + 1);
      scenario.push_back(Name(r.rel.scenario));
      interaction.push_back(r.interaction >= 0 ? Name(static_cast<InteractionType>(r.interaction)) : "-");
      for (int c = 0; c <= modes; ++c) {
        const EffectParts& e = r.effect[c];
        const double v[] = {e.final_m, e.path_m, e.away_m, e.along_m, e.side_m};
        for (int k = 0; k < 5; ++k) effect[c * 5 + k].push_back(v[k]);
      }
    });
  }
  py::dict d;
  d["scene"] = scene;
  d["frame"] = Column(frame);
  d["agent"] = Column(agent);
  d["neighbor"] = Column(neighbor);
  d["mode"] = Column(mode);
  d["scenario"] = scenario;
  d["interaction"] = interaction;
  for (int c = 0; c <= modes; ++c)
    for (int k = 0; k < 5; ++k)
      d[py::str((c < modes ? "mode" + std::to_string(c + 1) : std::string("own")) + "_" + parts[k])] =
          Column(effect[c * 5 + k]);
  return d;
}

// A model and the path it came from (the modes table loads it by path, as the CLI does).
struct Model {
  Predictor predictor;
  std::string path;
};

// eval's draws of every window (SampleWindows), the GIL released meanwhile: what sample_windows and
// single_windows hand out.
std::vector<Futures> EvalDraws(const Model& model, const std::vector<Window>& windows, int k, uint64_t seed) {
  CheckUser(k >= 1, "k: expected at least 1 sample, got " + std::to_string(k));
  py::gil_scoped_release free;
  return SampleWindows(model.predictor, windows, k, seed);
}

}  // namespace

void BindModel(py::module_& m) {
  py::class_<Model>(m, "Model", "A trained checkpoint (modescope train's best.pt, or assets/models/*.pt).")
      .def(py::init([](const std::string& path) { return std::make_unique<Model>(Model{Predictor::Load(path), path}); }),
           py::arg("path"))
      .def(
          "sample",
          [](const Model& self, const Window& w, int k, uint64_t seed) {
            return AgentsFirst(SampleOne(self.predictor, w, k, seed, Name(kDefaultSingleForecast)));
          },
          py::arg("window"), py::arg("k") = 20, py::arg("seed") = 1,
          "K joint futures of every agent of the window, (agents, K, 12, 2) metres; `modescope sample --frame "
          "OBS_FRAME` draws the same.")
      .def(
          "single",
          [](const Model& self, const Window& w, const std::string& method, int k, uint64_t seed) {
            const Futures f = SampleOne(self.predictor, w, k, seed, method);
            return FloatArray(f.most_likely_m, {f.agents, f.pred_steps, 2});
          },
          py::arg("window"), py::arg("method") = Name(kDefaultSingleForecast), py::arg("k") = 20, py::arg("seed") = 1,
          "The one forecast of every agent, (agents, 12, 2): mode, mixture-mean (default), mean, likely or medoid "
          "(the last three from the K samples), as --single.")
      .def(
          "sample_windows",
          [](const Model& self, const std::vector<Window>& windows, int k, uint64_t seed) {
            py::list out;
            for (const Futures& f : EvalDraws(self, windows, k, seed)) out.append(AgentsFirst(f));
            return out;
          },
          py::arg("windows"), py::arg("k") = 20, py::arg("seed") = 1,
          "eval's draws of every window, in order: one (agents, K, 12, 2) array per window; evaluate() of them gives "
          "`modescope eval --model`'s best-of-K numbers (its K = 1 columns need singles=single_windows(...)).")
      .def(
          "single_windows",
          [](const Model& self, const std::vector<Window>& windows, int k, uint64_t seed) {
            py::list out;
            for (const Futures& f : EvalDraws(self, windows, k, seed))
              out.append(FloatArray(f.most_likely_m, {f.agents, f.pred_steps, 2}));
            return out;
          },
          py::arg("windows"), py::arg("k") = 20, py::arg("seed") = 1,
          "The model's single forecast of every window, in order, as eval makes it beside the same draws: one "
          "(agents, 12, 2) array per window; evaluate(sample_windows(ws), singles=single_windows(ws)) gives every "
          "number of `modescope eval --model`.")
      .def(
          "modes", [](const Model& self, const std::string& data, const std::string& neighborhood) {
            return ModeColumns(self.path, data, neighborhood);
          },
          py::arg("data"), py::arg("neighborhood") = "",
          "Per-edge modes of every step of a file or folder: the columns of `modescope modes`'s CSV (p1..pG, mode "
          "1-based, relation indicators), as numpy arrays and lists; pandas.DataFrame takes the dict as is.")
      .def(
          "effects", [](const Model& self, const std::string& data) { return EffectColumns(self.predictor, data); },
          py::arg("data"),
          "What each edge does to its agent's forecast, at every window's last observed step: the columns of "
          "`modescope effects`'s effects.csv (per counterfactual mode1..modeG and own: final, path, away, along and "
          "side effect in metres against the neighbour left out).")
      .def_property_readonly("modes_count", [](const Model& self) { return self.predictor.Options().modes; },
                             "the number of interaction modes G")
      .def_property_readonly(
          "info",
          [](const Model& self) {
            const CheckpointInfo& i = self.predictor.Info();
            py::dict d;
            d["path"] = self.path;
            d["train_set"] = i.train_set;
            d["epoch"] = i.epoch;
            d["val_ade"] = i.val_ade;
            d["command"] = i.command;
            d["verified"] = i.verified;
            d["payload_digest"] = i.payload_digest;
            d["provenance"] = i.provenance.empty() ? py::object(py::none()) : FromJson(i.provenance);
            d["options"] = FromJson(self.predictor.Options().ToJson());
            return d;
          },
          "what the checkpoint says about how it was made (modescope info's fields)")
      .def("__repr__", [](const Model& self) { return "<modescope.Model " + self.path + ">"; });
}

}  // namespace modescope::python
