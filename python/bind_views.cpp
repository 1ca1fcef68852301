// Drawings: render (viewer/scene_view.h, the views `modescope render` writes) to an Image that
// numpy reads as (height, width, 3) RGB and Jupyter shows as PNG; read_image for PNG files.
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "base/user_error.h"
#include "model/data/predictions/predictions.h"
#include "renderer/image_sink.h"
#include "viewer/scene_view.h"
#include "python/bindings.h"

namespace modescope::python {
namespace {

// An image's RGB channels as (height, width, 3) uint8.
py::array_t<std::uint8_t> Rgb(const Image& image) {
  py::array_t<std::uint8_t> a({image.height, image.width, 3});
  auto out = a.mutable_unchecked<3>();
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) out(y, x, c) = image.Pixel(x, y)[c];
  return a;
}

Image Render(const std::string& data, const std::optional<std::string>& model, int frame, const std::string& view, int agent,
             int k, uint64_t seed, const std::string& single, const std::vector<int>& size, const std::string& background,
             const std::string& neighborhood, const py::object& predictions, double min_effect) {
  CheckUser(size.size() == 2, "size: expected (width, height)");
  ViewOptions o;
  o.view = ParseName<View>(kViewNames, view, "view");
  o.agent = agent;
  o.k = k;
  o.seed = seed;
  o.single = ParseSingleForecast(single);
  o.width = size[0];
  o.height = size[1];
  o.background = background;
  o.neighborhood = neighborhood;
  o.min_effect_m = min_effect;
  o.Check();
  CheckUser(model || !predictions.is_none(), "model: None needs predictions (the fan is then theirs alone)");
  CheckUser(predictions.is_none() || o.DrawsFan(),
            "predictions: they are drawn as a fan; give view='fan' or 'both'");
  std::shared_ptr<Predictions> p;
  std::string label;
  if (!predictions.is_none()) {
    const bool arrays = py::isinstance<py::list>(predictions) || py::isinstance<py::tuple>(predictions);
    p = PredictionsOf(predictions, arrays ? WindowsOf(data, "", "test") : std::vector<Window>{}, label);
  }
  py::gil_scoped_release free;
  const Scene scene = LoadScene(data);
  // model None: a fan of the predictions alone (SceneViewer without a model).
  std::optional<Predictor> m;
  if (model) m = Predictor::Load(*model);
  SceneViewer viewer(scene, m ? &*m : nullptr, o);
  viewer.SetPredictions(p.get());
  return viewer.Render(frame);
}

}  // namespace

void BindViews(py::module_& m) {
  py::class_<Image>(m, "Image", "A rendered view: numpy.asarray(image) is (height, width, 3) RGB; Jupyter shows it.")
      .def_readonly("width", &Image::width)
      .def_readonly("height", &Image::height)
      .def_property_readonly("rgb", &Rgb, "(height, width, 3) uint8")
      .def("__array__", [](const Image& i, const py::object&) { return Rgb(i); }, py::arg("dtype") = py::none())
      .def("_repr_png_", [](const Image& i) { return py::bytes(EncodePng(i)); })
      .def("save", [](const Image& i, const std::string& path) { WriteImage(path, i); }, py::arg("path"),
           "writes it as PNG (or any still format by extension), atomically")
      .def("__repr__", [](const Image& i) {
        return "<modescope.Image " + std::to_string(i.width) + "x" + std::to_string(i.height) + ">";
      });
  m.def("render", &Render, py::arg("data"), py::arg("model"), py::arg("frame"), py::arg("view") = "modes",
        py::arg("agent") = -1, py::arg("k") = 20, py::arg("seed") = 1, py::arg("single") = Name(kDefaultSingleForecast),
        py::arg("size") = std::vector<int>{1280, 720}, py::arg("background") = "", py::arg("neighborhood") = "",
        py::arg("predictions") = py::none(), py::arg("min_effect") = 0.05,
        "One view of a scene at a frame, as `modescope render` draws it: view modes, edges, fan or both; agent a "
        "pedestrian id (-1 every agent); min_effect: edges that move the forecast less (metres) thin and grey, as "
        "--min-effect (0 every edge in its mode); background 'scene' for the camera image; predictions (a predictions "
        "file, "
        "columns, or one (agents, K, 12, 2) array per window of windows(data), as evaluate takes them) whose samples "
        "make the fan instead of the model's; model None draws their fan alone (view 'fan').");
  m.def("read_image", [](const std::string& path) { return ReadImage(path); }, py::arg("path"),
        "An image file (PNG) as an Image, e.g. to compare with render().");
}

}  // namespace modescope::python
