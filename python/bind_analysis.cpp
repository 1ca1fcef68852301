// Scores and audits: evaluate (analysis/accuracy_table.h, `modescope eval`) and audit
// (analysis/audit.h, `modescope audit --format json`), returned as the CLI's JSON, parsed.
#include <pybind11/stl.h>

#include <memory>

#include "analysis/accuracy_table.h"
#include "analysis/audit.h"
#include "base/user_error.h"
#include "model/data/predictions/predictions.h"
#include "python/bindings.h"
#include "model/data/shipped_sets.h"
#include "viewer/commands.h"  // AssetsDir

namespace modescope::python {
namespace {


// Columns scene, obs_frame, agent, sample, frame, x, y (a dict, or a pandas DataFrame) as predictions.
std::shared_ptr<Predictions> FromColumns(const py::object& table) {
  auto p = std::make_shared<Predictions>();
  p->path = "predictions";
  for (const char* c : {"scene", "obs_frame", "agent", "sample", "frame", "x", "y"})
    CheckUser(py::bool_(table.attr("__contains__")(c)), std::string("predictions: no column ") + c +
                                                            " (expected scene, obs_frame, agent, sample, frame, x, y)");
  const auto scene = py::cast<std::vector<std::string>>(py::list(table["scene"]));
  const auto ints = [&](const char* c) { return py::cast<std::vector<long>>(py::array_t<long, py::array::forcecast>(table[c])); };
  const auto reals = [&](const char* c) { return py::cast<std::vector<double>>(py::array_t<double, py::array::forcecast>(table[c])); };
  const auto obs = ints("obs_frame"), agent = ints("agent"), sample = ints("sample"), frame = ints("frame");
  const auto x = reals("x"), y = reals("y");
  const size_t n = scene.size();
  CheckUser(obs.size() == n && agent.size() == n && sample.size() == n && frame.size() == n && x.size() == n && y.size() == n,
            "predictions: the columns differ in length");
  for (size_t i = 0; i < n; ++i)
    AddPrediction(*p, {scene[i], static_cast<int>(obs[i]), static_cast<int>(agent[i]), static_cast<int>(sample[i]),
                       static_cast<int>(frame[i]), x[i], y[i]},
                  static_cast<int>(i), "predictions row " + std::to_string(i) + ": ");
  FinishPredictions(*p);
  return p;
}

// One (agents, K, 12, 2) array per window of `windows`, in order, as predictions.
std::shared_ptr<Predictions> FromArrays(const py::list& arrays, const std::vector<Window>& windows) {
  auto p = std::make_shared<Predictions>();
  p->path = "predictions";
  const WindowOptions wo;
  CheckUser(arrays.size() == windows.size(), "predictions: " + std::to_string(arrays.size()) + " arrays for " +
                                                 std::to_string(windows.size()) + " windows (one per window, in order)");
  for (size_t w = 0; w < windows.size(); ++w) {
    const Window& win = windows[w];
    const std::string where = "predictions[" + std::to_string(w) + "]: ";
    const auto a = py::array_t<double, py::array::forcecast>(arrays[w]);
    CheckUser(a.ndim() == 4 && a.shape(0) == win.NumAgents() && a.shape(2) == wo.pred_steps && a.shape(3) == 2,
              where + "expected shape (" + std::to_string(win.NumAgents()) + ", K, " + std::to_string(wo.pred_steps) +
                  ", 2) for the window of " + win.scene + " ending at frame " + std::to_string(win.FrameOfStep(wo.obs_steps - 1)));
    const auto v = a.unchecked<4>();
    for (py::ssize_t ag = 0; ag < a.shape(0); ++ag)
      for (py::ssize_t s = 0; s < a.shape(1); ++s)
        for (int t = 0; t < wo.pred_steps; ++t)
          AddPrediction(*p, {win.scene, win.FrameOfStep(wo.obs_steps - 1), win.ped_ids[ag], static_cast<int>(s),
                             win.FrameOfStep(wo.obs_steps + t), v(ag, s, t, 0), v(ag, s, t, 1)},
                        0, where);
  }
  FinishPredictions(*p);
  return p;
}

}  // namespace

std::shared_ptr<Predictions> PredictionsOf(const py::object& predictions, const std::vector<Window>& windows,
                                           std::string& label) {
  if (py::isinstance<py::str>(predictions)) {
    label = py::cast<std::string>(predictions);
    py::gil_scoped_release free;
    return std::make_shared<Predictions>(ReadPredictions(label));
  }
  if (py::isinstance<py::list>(predictions) || py::isinstance<py::tuple>(predictions)) {
    label = "(arrays)";
    return FromArrays(py::list(predictions), windows);
  }
  label = "(columns)";
  return FromColumns(predictions);
}

namespace {

py::object Evaluate(const py::object& predictions, const std::string& model, const std::string& baseline,
                    const std::string& set, const std::string& split, const std::string& test, int k, uint64_t seed,
                    bool partial, const std::string& single, bool alone, double collision_radius,
                    const py::object& singles) {
  const bool given = !predictions.is_none();
  CheckUser((given ? 1 : 0) + (model.empty() ? 0 : 1) + (baseline.empty() ? 0 : 1) == 1,
            "evaluate: give exactly one of predictions, model= or baseline=");
  AccuracyRequest r;
  r.baseline = baseline;
  r.partial = partial;
  r.alone = alone;
  r.collisions.person_radius_m = collision_radius;
  r.k = k;
  r.seed = seed;
  if (!single.empty()) r.single = ParseSingleForecast(single);
  CheckUser(!given || single.empty() || r.single == SingleForecast::kSampleMean,
            "single: with predictions, K = 1 is sample 0 or mean (of the samples)");
  if (!test.empty()) r.targets.push_back({"-", test, test, model});
  else r.targets.push_back({set, split, AssetsDir() + "/data/eth_ucy/" + set + "/" + split, model});
  if (given) r.predictions = "(given)";  // named below by what was given
  r.Check(OptionStyle{false});  // the CLI's checks, in Python's names
  if (given) {
    const bool arrays = py::isinstance<py::list>(predictions) || py::isinstance<py::tuple>(predictions);
    r.given_predictions = PredictionsOf(
        predictions, arrays ? WindowsOf(test, test.empty() ? set : "", split) : std::vector<Window>{}, r.predictions);
    CheckUser(singles.is_none() || arrays, "singles: only with predictions given as arrays");
    CheckUser(singles.is_none() || single.empty(), "singles: give singles= or single=, not both");
    // Arrays of samples carry no single forecast: the K = 1 columns need singles=, not sample 0.
    r.no_single = arrays && singles.is_none() && single.empty();
    if (!singles.is_none()) {
      auto forecasts = std::make_shared<std::vector<std::vector<float>>>();
      for (const py::handle& h : py::list(singles)) {
        const auto a = py::array_t<float, py::array::forcecast>(py::reinterpret_borrow<py::object>(h));
        CheckUser(a.ndim() == 3 && a.shape(2) == 2, "singles: expected one (agents, 12, 2) array per window");
        forecasts->emplace_back(a.data(), a.data() + a.size());
      }
      r.given_singles = forecasts;
    }
  } else {
    CheckUser(singles.is_none(), "singles: only with predictions given as arrays");
  }
  r.label = given ? r.predictions : baseline.empty() ? model : baseline;
  AccuracyTable table;
  {
    py::gil_scoped_release free;
    table = EvaluateAccuracy(r);
  }
  return FromJson(ToJson(table));
}

}  // namespace

void BindAnalysis(py::module_& m) {
  m.def("evaluate", &Evaluate, py::arg("predictions") = py::none(), py::arg("model") = "", py::arg("baseline") = "",
        py::arg("set") = "zara1", py::arg("split") = "test", py::arg("test") = "", py::arg("k") = 20,
        py::arg("seed") = 1, py::arg("partial") = false, py::arg("single") = "", py::arg("alone") = false,
        py::arg("collision_radius") = 0.1, py::arg("singles") = py::none(),
        "ADE/FDE best-of-K in both conventions and K = 1 and the collision rates, as `modescope eval --json` gives "
        "them (alone=True: also with every neighbour left out, as --alone), of: predictions (a "
        "predictions CSV path; columns scene, obs_frame, agent, sample, frame, x, y as a dict or DataFrame; or one "
        "(agents, K, 12, 2) array per window of windows(set=, split=) in order), model= a checkpoint, or baseline= "
        "cv, kalman or cv-sampled; on set=/split= or test= a folder.");
  m.def(
      "audit",
      [](const std::vector<std::string>& paths, bool keep_going) {
        AuditOptions o;
        o.keep_going = keep_going;
        AuditReport report;
        {
          py::gil_scoped_release free;
          report = Audit(paths, o);
        }
        return FromJson(FormatAuditJson(report));
      },
      py::arg("paths"), py::arg("keep_going") = false,
      "Statistics and anomalies of trajectory files or folders, as `modescope audit --format json` gives them.");
  m.def(
      "audit", [](const std::string& path, bool keep_going) {
        AuditOptions o;
        o.keep_going = keep_going;
        return FromJson(FormatAuditJson(Audit({path}, o)));
      },
      py::arg("path"), py::arg("keep_going") = false);
}

}  // namespace modescope::python
