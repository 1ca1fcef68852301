// The model: Model(path) with sample, single, sample_windows, modes and info (model/predictor.h,
// model/evaluate.h; the modes table is analysis/mode_table.h's, the rows `modescope modes` writes).
#include <pybind11/stl.h>

#include <memory>
#include <optional>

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
  std::optional<ColumnBuffers<ModeRow>> columns;
  {
    py::gil_scoped_release free;
    StreamModeRows(
        data, source, RelationOptions{}, SceneOptions{}, [&](int g) { columns.emplace(ModeTableColumns(g)); },
        [&](const ModeRow& r) { columns->Add(r); });
  }
  return columns ? columns->ToDict() : py::dict();
}

// Every edge's effects (`modescope effects`'s effects.csv) as columns of the same names.
py::dict EffectColumns(const Predictor& model, const std::string& data) {
  ColumnBuffers<EffectRow> columns(EffectTableColumns(model.Options().modes));
  {
    py::gil_scoped_release free;
    const std::vector<Scene> scenes = LoadScenes(data);
    ForEachEffectRow(model, scenes, EffectsOptions{}, [&](const EffectRow& r) { columns.Add(r); });
  }
  return columns.ToDict();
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
