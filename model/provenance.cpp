#include "model/provenance.h"

#include <torch/version.h>

#include <nlohmann/json.hpp>
#include <type_traits>

#include "base/digest.h"
#include "base/user_error.h"
#include "model/predictor.h"

namespace modescope {

std::string LibTorchVersion() { return TORCH_VERSION; }

Provenance CurrentProvenance(const std::string& command, const std::vector<std::string>& files,
                             const std::string& root, const std::string& root_shown) {
  Provenance p;
  if (!root.empty()) p.data_root = root_shown.empty() ? root : root_shown;
  p.build = ThisBuild();
  p.libtorch_version = LibTorchVersion();
  p.numerics = CurrentNumerics();
  p.command = command;
  for (const std::string& f : files) {
    std::string path = f;
    if (!root.empty() && f.size() > root.size() && f.compare(0, root.size(), root) == 0 && f[root.size()] == '/')
      path = f.substr(root.size() + 1);
    p.data_files.emplace_back(path, ChecksumFiles({f}));
  }
  return p;
}

namespace {

// Every field but the data files under its JSON key, in the record's order: f(key, field) for
// a Provenance or a const Provenance.
template <typename P, typename F>
void ForEachField(P& p, F f) {
  f("modescope_version", p.build.version);
  f("git_commit", p.build.git_commit);
  f("git_dirty", p.build.git_dirty);
  f("compiler", p.build.compiler);
  f("flags", p.build.flags);
  f("build_type", p.build.build_type);
  f("libtorch_version", p.libtorch_version);
  f("openblas_config", p.numerics.openblas_config);
  f("numerics", p.numerics.path);
  f("cpu", p.numerics.cpu);
  f("openblas_core", p.numerics.openblas_core);
  f("aten_capability", p.numerics.aten_capability);
  f("avx512_kernels", p.numerics.avx512_kernels);
  f("command", p.command);
}

}  // namespace

std::string ToJson(const Provenance& p) {
  nlohmann::ordered_json j;
  ForEachField(p, [&](const char* key, const auto& value) { j[key] = value; });
  if (!p.data_root.empty()) j["data_root"] = p.data_root;  // absent: paths as given
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& [path, sha] : p.data_files) files.push_back({{"path", path}, {"sha256", sha}});
  j["data_files"] = files;
  return j.dump();
}

Provenance ProvenanceFromJson(const std::string& json, const std::string& where) {
  Provenance p;
  try {
    const auto j = nlohmann::json::parse(json);
    ForEachField(p, [&](const char* key, auto& value) {
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, bool>) value = j.value(key, false);
      else value = j.contains(key) ? j.at(key).get<std::string>() : std::string("not recorded");
    });
    p.data_root = j.value("data_root", std::string());
    if (j.contains("data_files"))
      for (const auto& f : j.at("data_files")) p.data_files.emplace_back(f.at("path").get<std::string>(), f.at("sha256").get<std::string>());
  } catch (const nlohmann::json::exception& e) {
    throw UserError(where + ": unreadable provenance (" + e.what() + ")");
  }
  return p;
}

std::string DescribeProvenance(const Provenance& p, bool with_files) {
  std::string s;
  auto line = [&](const char* key, const std::string& value) { s += std::string("  ") + key + ": " + value + "\n"; };
  const BuildInfo& b = p.build;
  const NumericsReport& n = p.numerics;
  line("modescope", b.version + " (git " + b.git_commit +
                        (b.git_dirty == "true" ? ", with uncommitted changes" : b.git_dirty == "false" ? ", clean" : "") + ")");
  line("built by", b.compiler + ", " + b.build_type + ", flags \"" + b.flags + "\"");
  line("LibTorch", p.libtorch_version);
  line("OpenBLAS", n.openblas_config);
  line("numerics", n.path + " (OpenBLAS core " + n.openblas_core + ", ATen " + n.aten_capability + ", AVX-512 kernels " +
                       (n.avx512_kernels ? "on" : "off") + ")");
  line("CPU", n.cpu);
  if (!p.command.empty()) line("command", p.command);
  if (with_files) {
    line("data files", std::to_string(p.data_files.size()) + (p.data_root.empty() ? "" : ", under " + p.data_root));
    for (const auto& [path, sha] : p.data_files) s += "    " + sha + "  " + path + "\n";
  }
  return s;
}

}  // namespace modescope
