// The numerical path (model/numerics.h): the portable default trains the same weights whatever
// kernel choice the environment asks for; --numerics fastest takes the environment's choice; every
// checkpoint and log says which, with the rest of its provenance (model/provenance.h).
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/digest.h"
#include "model/predictor.h"
#include "model/data/scene.h"
#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

namespace modescope {
namespace {

bool CpuHas(const std::string& flag) {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("flags", 0) == 0) return (line + " ").find(" " + flag + " ") != std::string::npos;
  return false;
}

// `info --json` of a one-epoch hotel run (seed 3, --rotate, the first 24 windows) trained under `env`.
nlohmann::json TinyRun(const std::string& env, const std::string& flags, const test::TempDir& dir) {
  const std::string run = dir.Path("run" + std::to_string(std::hash<std::string>()(env + flags)));
  const Run t = Shell("env -u MODESCOPE_NUMERICS " + env + " " + MODESCOPE_BINARY + " " + flags +
                          " train --set hotel --epochs 1 --seed 3 --rotate --max-windows 24 --val-k 2 --out " + run,
                      dir);
  INFO(t.err);
  REQUIRE(t.code == 0);
  const Run info = Modescope("info " + run + "/last.pt --json", dir);
  REQUIRE(info.code == 0);
  return nlohmann::json::parse(info.out);
}

}  // namespace

TEST_CASE("the portable path trains the same weights under every kernel choice the environment makes", "[numerics]") {
  test::TempDir dir;
  std::vector<std::string> envs = {"OPENBLAS_CORETYPE=Zen ATEN_CPU_CAPABILITY=default MODESCOPE_AVX512=1",
                                   "OPENBLAS_CORETYPE=Haswell ATEN_CPU_CAPABILITY=avx2 MODESCOPE_AVX512=0",
                                   // OpenBLAS already on Haswell: no restart, the rest set in the process
                                   "OPENBLAS_CORETYPE=Haswell ATEN_CPU_CAPABILITY=default MODESCOPE_AVX512=1 "
                                   "OPENBLAS_NUM_THREADS=2 OMP_NUM_THREADS=2"};
  if (CpuHas("avx512f")) envs.push_back("OPENBLAS_CORETYPE=SkylakeX ATEN_CPU_CAPABILITY=avx512 MODESCOPE_AVX512=1");
  std::string weights;
  for (const std::string& env : envs) {
    INFO(env);
    const auto j = TinyRun(env, "", dir);
    CHECK(j["provenance"]["numerics"] == "portable");
    CHECK(j["provenance"]["openblas_core"] == "Haswell");
    CHECK(j["provenance"]["aten_capability"] == "avx2");
    CHECK(j["provenance"]["avx512_kernels"] == false);
    if (weights.empty()) weights = j["weights_sha256"];
    CHECK(j["weights_sha256"] == weights);
  }
}

TEST_CASE("--numerics fastest takes the environment's kernel choice and says so", "[numerics]") {
  test::TempDir dir;
  const auto j = TinyRun("OPENBLAS_CORETYPE=Zen", "--numerics fastest", dir);
  CHECK(j["provenance"]["numerics"] == "fastest");
  CHECK(j["provenance"]["openblas_core"] == "Zen");
  CHECK(j["provenance"]["aten_capability"] == "detected");
  // A portable parent's pins are not inherited by a fastest child (MODESCOPE_NUMERICS=portable set).
  const Run v = Shell("env MODESCOPE_NUMERICS=portable OPENBLAS_CORETYPE=Haswell MODESCOPE_AVX512=0 " +
                          std::string(MODESCOPE_BINARY) + " --numerics fastest --version",
                      dir);
  REQUIRE(v.code == 0);
  CHECK(v.out.find("numerics fastest") != std::string::npos);
  CHECK(v.out.find("ATen detected") != std::string::npos);
}

TEST_CASE("--version names the build, the libraries and the numerical path; a bad path is one line", "[numerics]") {
  test::TempDir dir;
  const Run v = Modescope("--version", dir);
  REQUIRE(v.code == 0);
  CHECK(v.out.rfind("modescope 0.1 (git ", 0) == 0);
  CHECK(v.out.find("LibTorch 1.13") != std::string::npos);
  CHECK(v.out.find("OpenBLAS OpenBLAS 0.3") != std::string::npos);
  CHECK(v.out.find("numerics portable: OpenBLAS core Haswell, ATen avx2, AVX-512 kernels off") != std::string::npos);
  const Run bad = Modescope("--numerics quick audit " + std::string(MODESCOPE_ASSETS_DIR) + "/data/eth_ucy/zara1/test", dir);
  CHECK(bad.code == 2);
  CHECK(bad.err == "modescope: error: --numerics: expected portable or fastest, got 'quick'\n");
  CHECK(bad.out.empty());
}

TEST_CASE("a checkpoint and its log record what made them; info reads old and new", "[numerics]") {
  test::TempDir dir;
  const std::string run = dir.Path("run");
  REQUIRE(Modescope("train --set zara1 --epochs 1 --max-windows 16 --val-k 2 --out " + run, dir).code == 0);
  const Run info = Modescope("info " + run + "/best.pt --json", dir);
  REQUIRE(info.code == 0);
  const auto j = nlohmann::json::parse(info.out);
  const auto& p = j["provenance"];
  CHECK(p["command"].get<std::string>().find("train --set zara1 --epochs 1") != std::string::npos);
  CHECK(p["git_commit"].get<std::string>().size() == 40);
  CHECK(p["compiler"].get<std::string>().rfind("GNU ", 0) == 0);
  CHECK(p["build_type"] == "Release");
  CHECK(p["libtorch_version"].get<std::string>().rfind("1.13", 0) == 0);
  CHECK(j["training"]["epochs"] == 1);
  CHECK(j["training"]["epoch"] == 1);
  CHECK(j["verified"] == true);
  // Every file read, train then val, each with its own SHA-256, its path relative to the data root (no
  // machine's folders: the record reads the same wherever it was trained).
  const std::string root = std::string(MODESCOPE_ASSETS_DIR) + "/data/eth_ucy/";
  std::vector<std::string> files = ListSceneFiles(root + "zara1/train");
  for (const std::string& f : ListSceneFiles(root + "zara1/val")) files.push_back(f);
  REQUIRE(p["data_files"].size() == files.size());
  CHECK(p["data_root"] == "the shipped ETH/UCY data (data/eth_ucy of the assets)");
  for (size_t i = 0; i < files.size(); ++i) {
    CHECK(p["data_files"][i]["path"] == files[i].substr(root.size()));
    CHECK(p["data_files"][i]["path"].get<std::string>().rfind("zara1/", 0) == 0);
    CHECK(p["data_files"][i]["sha256"] == ChecksumFiles({files[i]}));
  }
  CHECK(info.out.find(MODESCOPE_ASSETS_DIR) == std::string::npos);
  // A data root the user names is recorded as named.
  const std::string rel = dir.Path("rel");
  REQUIRE(Modescope("train --set zara1 --data-root " + root + " --epochs 1 --max-windows 4 --val-k 2 --out " + rel, dir).code == 0);
  const auto named = nlohmann::json::parse(Modescope("info " + rel + "/best.pt --json", dir).out)["provenance"];
  CHECK(named["data_root"] == root);
  CHECK(named["data_files"][0]["path"] == files[0].substr(root.size()));
  // The log's first line is the same provenance.
  const std::string first = test::Head(run + "/train.log", 1);
  REQUIRE(first.rfind("# provenance: ", 0) == 0);
  CHECK(nlohmann::json::parse(first.substr(14)) == p);
  // The text form.
  const Run text = Modescope("info " + run + "/best.pt", dir);
  CHECK(text.out.find("numerics: portable (OpenBLAS core Haswell, ATen avx2, AVX-512 kernels off)") != std::string::npos);
  CHECK(text.out.find("payload SHA-256: " + j["payload_sha256"].get<std::string>() + " (verified)") != std::string::npos);

  // A checkpoint from before provenance loads as before and says so.
  // (Issue 23's study checkpoints are; the shipped models have been retrained since.)
  const std::string old = std::string(MODESCOPE_ASSETS_DIR) + "/models/study/zara1-anchor-s1.pt";
  const auto o = nlohmann::json::parse(Modescope("info " + old + " --json", dir).out);
  CHECK(o["provenance"] == "not recorded");
  CHECK(o["training"]["epochs"] == "not recorded");
  CHECK(o["verified"] == true);
  CHECK(o["weights_sha256"] == Predictor::Load(old).WeightsDigest());
  CHECK(Modescope("info " + old, dir).out.find("provenance\n  not recorded") != std::string::npos);
  const Run missing = Modescope("info " + dir.Path("nope.pt"), dir);
  CHECK(missing.code == 1);
  CHECK(Lines(missing.err) == 1);
}

TEST_CASE("modescope --help keeps every command name in its column", "[numerics]") {
  test::TempDir dir;
  const Run h = Modescope("--help", dir);
  REQUIRE(h.code == 0);
  std::stringstream ss(h.out);
  std::string line;
  while (std::getline(ss, line) && line != "commands:") {
  }
  size_t column = 0;
  int commands = 0;
  while (std::getline(ss, line) && !line.empty()) {
    INFO(line);
    REQUIRE(line.rfind("  ", 0) == 0);
    const size_t name_end = line.find(' ', 2);
    const size_t summary = line.find_first_not_of(' ', name_end);
    CHECK(summary - name_end >= 2);  // at least two spaces after the longest name
    if (column == 0) column = summary;
    CHECK(summary == column);
    ++commands;
  }
  CHECK(commands >= 20);
}

}  // namespace modescope
