// Files and windows: read_trajectories, windows, Window (model/data/scene.h, model/data/window.h).
#include <pybind11/stl.h>

#include <string>

#include "base/user_error.h"
#include "model/data/scene.h"
#include "model/data/window.h"
#include "python/bindings.h"
#include "viewer/commands.h"  // AssetsDir

namespace modescope::python {
namespace {

SceneOptions SceneOptionsOf(const std::string& format, int frame_step, double fps) {
  SceneOptions o;
  o.format = format;
  o.frame_step = frame_step;
  if (fps > 0) o.step_s = 1.0 / fps;
  o.Check();
  return o;
}

// The folder of a shipped set's split, or `path`.
std::string DataOf(const std::string& path, const std::string& set, const std::string& split) {
  CheckUser(path.empty() != set.empty(), "windows: give path= or set= (not both)");
  if (!path.empty()) return path;
  CheckUser(split == "test" || split == "val" || split == "train", "split: expected test, val or train, got \"" + split + "\"");
  return AssetsDir() + "/data/eth_ucy/" + set + "/" + split;
}

}  // namespace

std::vector<Window> WindowsOf(const std::string& path, const std::string& set, const std::string& split) {
  return BuildFolderWindows(DataOf(path, set, split), WindowOptions{});
}

void BindData(py::module_& m) {
  m.def(
      "read_trajectories",
      [](const std::string& path, const std::string& format, int frame_step, double fps) {
        const SceneOptions o = SceneOptionsOf(format, frame_step, fps);
        std::vector<int> frame, agent;
        std::vector<double> x, y;
        std::vector<std::string> scene;
        for (const Scene& s : LoadScenes(path, o))
          for (const Track& t : s.tracks)
            for (size_t i = 0; i < t.steps.size(); ++i) {
              scene.push_back(s.name);
              frame.push_back(s.FrameOfStep(t.steps[i]));
              agent.push_back(t.ped_id);
              x.push_back(t.pos_m[i].x());
              y.push_back(t.pos_m[i].y());
            }
        py::dict d;
        d["scene"] = scene;
        d["frame"] = Column(frame);
        d["agent"] = Column(agent);
        d["x"] = Column(x);
        d["y"] = Column(y);
        return d;
      },
      py::arg("path"), py::arg("format") = "", py::arg("frame_step") = 0, py::arg("fps") = 0.0,
      "Every position of a trajectory file or folder (any supported format) as columns scene, frame, agent, x, y "
      "(metres), per pedestrian in frame order; pandas.DataFrame takes the dict as is.");

  py::class_<Window>(m, "Window", "One window: 8 observed and 12 predicted steps of every agent present throughout.")
      .def_readonly("scene", &Window::scene, "the data file's name")
      .def_readonly("start_frame", &Window::start_frame, "the first observed frame")
      .def_readonly("frame_step", &Window::frame_step, "frame ids per step")
      .def_property_readonly(
          "obs_frame", [](const Window& w) { return w.FrameOfStep(WindowOptions{}.obs_steps - 1); },
          "the last observed frame (it names the window in predictions files)")
      .def_property_readonly("agents", [](const Window& w) { return Column(w.ped_ids); }, "pedestrian ids, ascending")
      .def_property_readonly(
          "frames",
          [](const Window& w) {
            std::vector<int> f;
            for (int t = 0; t < w.num_steps; ++t) f.push_back(w.FrameOfStep(t));
            return Column(f);
          },
          "the window's frame ids")
      .def_property_readonly(
          "positions", [](const Window& w) { return FloatArray(w.pos_m, {w.NumAgents(), w.num_steps, 2}); },
          "(agents, 20, 2) metres")
      .def_property_readonly(
          "observed",
          [](const Window& w) {
            const int obs = WindowOptions{}.obs_steps;
            std::vector<float> v;
            for (int a = 0; a < w.NumAgents(); ++a)
              v.insert(v.end(), w.pos_m.begin() + a * w.num_steps * 2, w.pos_m.begin() + (a * w.num_steps + obs) * 2);
            return FloatArray(v, {w.NumAgents(), obs, 2});
          },
          "(agents, 8, 2) the observed positions")
      .def_property_readonly(
          "future",
          [](const Window& w) {
            const int obs = WindowOptions{}.obs_steps;
            std::vector<float> v;
            for (int a = 0; a < w.NumAgents(); ++a)
              v.insert(v.end(), w.pos_m.begin() + (a * w.num_steps + obs) * 2, w.pos_m.begin() + (a + 1) * w.num_steps * 2);
            return FloatArray(v, {w.NumAgents(), w.num_steps - obs, 2});
          },
          "(agents, 12, 2) the true future")
      .def("__repr__", [](const Window& w) {
        return "<modescope.Window " + w.scene + " obs_frame " + std::to_string(w.FrameOfStep(WindowOptions{}.obs_steps - 1)) +
               ", " + std::to_string(w.NumAgents()) + " agents>";
      });

  m.def("windows", &WindowsOf, py::arg("path") = "", py::arg("set") = "", py::arg("split") = "test",
        "The 8 + 12 windows (with at least two agents) of a file or folder, or of a shipped set's split "
        "(set='zara1', split='test'), in the order eval scores them.");
}

}  // namespace modescope::python
