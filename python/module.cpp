// `import modescope`: the module's entry point. Errors the CLI prints as one line raise
// FileNotFoundError (a missing file) or ValueError with that line; the numerical path is pinned as
// the CLI pins it where the process still allows it (docs/PYTHON.md, "Same numbers as the CLI").
#include <cstdlib>
#include <string>

#include "base/build_info.h"
#include "base/user_error.h"
#include "model/compute_threads.h"
#include "model/numerics.h"
#include "model/predictor.h"
#include "python/bindings.h"

namespace modescope::python {
namespace {

// The CLI's missing-file messages all say "no such file", "no such checkpoint file" or "no such
// file or folder".
bool IsMissingFile(const std::string& message) { return message.find("no such ") != std::string::npos; }

void PinNumerics() {
  const char* asked = std::getenv(kNumericsVariable);
  const NumericPath path = ParseNumericPath(asked && *asked ? asked : "portable");
  if (!PinNumericPathInProcess(path)) {
    unsetenv(kNumericsVariable);  // numerics() then says "unpinned", as it is
    PyErr_WarnEx(PyExc_RuntimeWarning,
                 "modescope: OpenBLAS was loaded before modescope could choose its kernels, so sums may differ from "
                 "the modescope command's in the last bits; for the same numbers start Python with "
                 "OPENBLAS_CORETYPE=Haswell (docs/PYTHON.md)",
                 1);
  }
  SetComputeThreads(1);
}

}  // namespace
}  // namespace modescope::python

PYBIND11_MODULE(_modescope, m) {
  namespace py = pybind11;
  using namespace modescope;
  m.doc() = "modescope: learn, compute and show how pedestrians interact in crowds (the C++ library, from Python)";
  m.attr("__version__") = ThisBuild().version;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UserError& e) {
      PyErr_SetString(python::IsMissingFile(e.what()) ? PyExc_FileNotFoundError : PyExc_ValueError, e.what());
    }
  });
  python::PinNumerics();
  m.def(
      "numerics",
      [] {
        const NumericsReport r = CurrentNumerics();
        py::dict d;
        d["path"] = r.path;
        d["cpu"] = r.cpu;
        d["openblas_core"] = r.openblas_core;
        d["aten_capability"] = r.aten_capability;
        d["avx512_kernels"] = r.avx512_kernels;
        d["version"] = VersionLine(ThisBuild());
        return d;
      },
      "What computes this process's sums: the numerical path (portable, fastest or unpinned), the CPU and kernels.");
  python::BindData(m);
  python::BindModel(m);
  python::BindAnalysis(m);
  python::BindViews(m);
}
