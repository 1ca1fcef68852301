#include "model/provenance.h"

#include <torch/version.h>

#include <nlohmann/json.hpp>

#include "base/build_info.h"
#include "base/user_error.h"
#include "model/numerics.h"
#include "model/predictor.h"

namespace modescope {

std::string LibTorchVersion() { return TORCH_VERSION; }

Provenance CurrentProvenance(const std::string& command, const std::vector<std::string>& files) {
  Provenance p;
  const BuildInfo b = ThisBuild();
  p.modescope_version = b.version;
  p.git_commit = b.git_commit;
  p.git_dirty = b.git_dirty;
  p.compiler = b.compiler;
  p.flags = b.flags;
  p.build_type = b.build_type;
  p.libtorch_version = LibTorchVersion();
  const NumericsReport n = CurrentNumerics();
  p.openblas_config = n.openblas_config;
  p.numerics = n.path;
  p.cpu = n.cpu;
  p.openblas_core = n.openblas_core;
  p.aten_capability = n.aten_capability;
  p.avx512_kernels = n.avx512_kernels;
  p.command = command;
  for (const std::string& f : files) p.data_files.emplace_back(f, ChecksumFiles({f}));
  return p;
}

std::string ToJson(const Provenance& p) {
  nlohmann::ordered_json j;
  j["modescope_version"] = p.modescope_version;
  j["git_commit"] = p.git_commit;
  j["git_dirty"] = p.git_dirty;
  j["compiler"] = p.compiler;
  j["flags"] = p.flags;
  j["build_type"] = p.build_type;
  j["libtorch_version"] = p.libtorch_version;
  j["openblas_config"] = p.openblas_config;
  j["numerics"] = p.numerics;
  j["cpu"] = p.cpu;
  j["openblas_core"] = p.openblas_core;
  j["aten_capability"] = p.aten_capability;
  j["avx512_kernels"] = p.avx512_kernels;
  j["command"] = p.command;
  nlohmann::ordered_json files = nlohmann::ordered_json::array();
  for (const auto& [path, sha] : p.data_files) files.push_back({{"path", path}, {"sha256", sha}});
  j["data_files"] = files;
  return j.dump();
}

Provenance ProvenanceFromJson(const std::string& json, const std::string& where) {
  Provenance p;
  try {
    const auto j = nlohmann::json::parse(json);
    auto str = [&](const char* key) { return j.contains(key) ? j.at(key).get<std::string>() : std::string("not recorded"); };
    p.modescope_version = str("modescope_version");
    p.git_commit = str("git_commit");
    p.git_dirty = str("git_dirty");
    p.compiler = str("compiler");
    p.flags = str("flags");
    p.build_type = str("build_type");
    p.libtorch_version = str("libtorch_version");
    p.openblas_config = str("openblas_config");
    p.numerics = str("numerics");
    p.cpu = str("cpu");
    p.openblas_core = str("openblas_core");
    p.aten_capability = str("aten_capability");
    p.avx512_kernels = j.value("avx512_kernels", false);
    p.command = str("command");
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
  line("modescope", p.modescope_version + " (git " + p.git_commit + (p.git_dirty == "true" ? ", with uncommitted changes" : p.git_dirty == "false" ? ", clean" : "") + ")");
  line("built by", p.compiler + ", " + p.build_type + ", flags \"" + p.flags + "\"");
  line("LibTorch", p.libtorch_version);
  line("OpenBLAS", p.openblas_config);
  line("numerics", p.numerics + " (OpenBLAS core " + p.openblas_core + ", ATen " + p.aten_capability + ", AVX-512 kernels " +
                       (p.avx512_kernels ? "on" : "off") + ")");
  line("CPU", p.cpu);
  if (!p.command.empty()) line("command", p.command);
  if (with_files) {
    line("data files", std::to_string(p.data_files.size()));
    for (const auto& [path, sha] : p.data_files) s += "    " + sha + "  " + path + "\n";
  }
  return s;
}

}  // namespace modescope
