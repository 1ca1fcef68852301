#pragma once
// The module's rooms (module.cpp registers them) and the array helpers they share.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "base/column_table.h"
#include "model/data/predictions/predictions.h"
#include "model/data/window.h"

namespace modescope::python {

namespace py = pybind11;

void BindData(py::module_& m);      // read_trajectories, windows, Window
void BindModel(py::module_& m);     // Model: sample, single, modes, info
void BindAnalysis(py::module_& m);  // evaluate, audit
void BindViews(py::module_& m);     // render, Image, read_image

// The windows of `path`, or of a shipped set's split (bind_data.cpp).
std::vector<Window> WindowsOf(const std::string& path, const std::string& set, const std::string& split);

// Predictions from Python (bind_analysis.cpp): a predictions file's path (CSV or .ndjson), columns
// scene, obs_frame, agent, sample, frame, x, y (a dict or DataFrame), or one (agents, K, 12, 2) array
// per window of `windows`, in order. `label` is set to what names them.
std::shared_ptr<Predictions> PredictionsOf(const py::object& predictions, const std::vector<Window>& windows,
                                           std::string& label);

// A copy of `values` as a float32 array of `shape` (row-major).
inline py::array_t<float> FloatArray(const std::vector<float>& values, const std::vector<py::ssize_t>& shape) {
  py::array_t<float> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

// A copy of `values` as a one-dimensional array.
template <typename T>
py::array_t<T> Column(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

// A table's rows gathered column by column (base/column_table.h) and handed to Python as a dict
// named as the CSV's header names them: integers as int32, reals as float64 (NaN where the CSV is
// blank), kFloat as float32, text as lists of str. Add needs no GIL; ToDict does.
template <typename Row>
class ColumnBuffers {
 public:
  explicit ColumnBuffers(ColumnTable<Row> table)
      : table_(std::move(table)), ints_(table_.size()), reals_(table_.size()), floats_(table_.size()), texts_(table_.size()) {}
  void Add(const Row& row) {
    for (size_t k = 0; k < table_.size(); ++k) {
      table_[k].get(row, cell_);
      switch (table_[k].kind) {
        case CellKind::kInt: ints_[k].push_back(static_cast<int>(cell_.integer)); break;
        case CellKind::kReal: reals_[k].push_back(cell_.real); break;
        case CellKind::kFloat: floats_[k].push_back(static_cast<float>(cell_.real)); break;
        case CellKind::kText: texts_[k].push_back(cell_.text); break;
      }
    }
  }
  py::dict ToDict() const {
    py::dict d;
    for (size_t k = 0; k < table_.size(); ++k) {
      const py::str name(table_[k].name);
      switch (table_[k].kind) {
        case CellKind::kInt: d[name] = Column(ints_[k]); break;
        case CellKind::kReal: d[name] = Column(reals_[k]); break;
        case CellKind::kFloat: d[name] = Column(floats_[k]); break;
        case CellKind::kText: d[name] = py::cast(texts_[k]); break;
      }
    }
    return d;
  }

 private:
  ColumnTable<Row> table_;
  Cell cell_;
  std::vector<std::vector<int>> ints_;
  std::vector<std::vector<double>> reals_;
  std::vector<std::vector<float>> floats_;
  std::vector<std::vector<std::string>> texts_;
};

// JSON text (the CLI's own) as Python objects.
inline py::object FromJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace modescope::python
