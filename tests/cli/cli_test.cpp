// End-to-end runs of the `modescope` binary: exit codes, one-line errors, outputs.
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;


TEST_CASE("CLI: help lists the commands; unknown command fails", "[cli]") {
  test::TempDir dir;
  Run r = Modescope("--help", dir);
  CHECK(r.code == 0);
  CHECK(r.out.find("audit") != std::string::npos);
  r = Modescope("audit --help", dir);
  CHECK(r.code == 0);
  CHECK(r.out.find("--format") != std::string::npos);
  r = Modescope("frobnicate", dir);
  CHECK(r.code == 2);
  CHECK(Lines(r.err) == 1);
}

TEST_CASE("CLI: every command's --help lists its options and a worked example, and does nothing else", "[cli]") {
  test::TempDir dir;
  for (const char* name : {"audit", "convert", "train", "eval", "calibrate", "sample", "render", "calibrate-scene", "video",
                           "sheet", "modes", "stats", "agree", "rate-check", "order-modes", "gallery", "neighborhoods", "inspect",
                           "report", "bench"}) {
    INFO(name);
    const Run r = Modescope(std::string(name) + " --help", dir);
    CHECK(r.code == 0);
    CHECK(r.out.find("Usage:") != std::string::npos);
    CHECK(r.out.find("  -h, --help") != std::string::npos);
    // "Example: modescope NAME ..." or "Examples:" with one "  modescope NAME ..." per line.
    const size_t ex = r.out.find("\nExample");
    REQUIRE(ex != std::string::npos);
    CHECK(r.out.find("modescope " + std::string(name) + " ", ex) != std::string::npos);
    CHECK(r.err.empty());
  }
  // --help writes nothing: the folder holds only the captured streams.
  for (const auto& e : std::filesystem::directory_iterator(dir.Path()))
    CHECK((e.path().filename() == "stdout.txt" || e.path().filename() == "stderr.txt"));
}

TEST_CASE("CLI: audit of a split writes JSON atomically with the documented keys", "[cli]") {
  test::TempDir dir;
  const std::string out = dir.Path("audit.json");
  Run r = Modescope("audit " + test::EthUcyDir() + "/zara1/test --format json --out " + out, dir);
  REQUIRE(r.code == 0);
  std::ifstream in(out);
  const auto j = nlohmann::json::parse(in);
  REQUIRE(j["files"].size() == 1);
  CHECK(j["files"][0]["rows"] == 5153);
  CHECK(j["files"][0]["windows"]["min2"] == 2253);
  CHECK(j["total"]["pedestrians"] == 148);
  // Nothing but the report is left in the folder.
  size_t entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.Path())) entries += e.path().filename() != "stdout.txt" && e.path().filename() != "stderr.txt";
  CHECK(entries == 1);
}

TEST_CASE("CLI: bad input gives one line naming file and line, non-zero exit, no output file", "[cli]") {
  test::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"empty.txt", ""},
      {"columns.txt", "0 1 2 3\n10 1 2\n"},
      {"number.txt", "0 1 x 3\n"},
      {"nan.txt", "0 1 NaN 3\n"},
      {"duplicate.txt", "0 1 2 3\n0 1 2 3\n"},
      {"grid.txt", "0 1 2 3\n13 1 2 3\n"},
      {"binary.txt", std::string("\x7f" "ELF\x02\x01\x01\x00\x00", 9)},
  };
  for (const auto& [name, text] : cases) {
    INFO(name);
    const std::string file = test::WriteText(dir.Path("in/" + name), text);
    const std::string out = dir.Path("report.md");
    // An explicit step: found from the data, 0 and 13 would make a 13-frame grid.
    Run r = Modescope("audit " + file + " --frame-step 10 --out " + out, dir);
    CHECK(r.code == 1);
    CHECK(Lines(r.err) == 1);
    CHECK(r.err.find(file + ":") != std::string::npos);
    CHECK(!std::filesystem::exists(out));
  }
  Run r = Modescope("audit " + dir.Path("missing-folder"), dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("missing-folder: no such file or folder") != std::string::npos);
  r = Modescope("audit " + test::EthUcyDir() + "/zara1/test --format xml", dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("--format") != std::string::npos);
  r = Modescope("audit " + test::EthUcyDir() + "/zara1/test --out " + dir.Path("no/such/dir/a.md"), dir);
  CHECK(r.code == 1);
  CHECK(Lines(r.err) == 1);
}

TEST_CASE("CLI: audit --keep-going lists an unreadable file and audits the rest; steps found per file", "[cli]") {
  test::TempDir dir;
  test::WriteText(dir.Path("tree/a/good.txt"), "0 1 0 0\n12 1 0.5 0\n24 1 1.0 0\n");  // a 12-frame grid, as Stanford's
  test::WriteText(dir.Path("tree/a/bad.txt"), "0 1 0 0\n10 1 x 0\n");
  Run r = Modescope("audit " + dir.Path("tree") + " --format json", dir);
  CHECK(r.code == 1);  // without --keep-going the first unreadable file ends the audit
  CHECK(r.err.find("bad.txt:2:") != std::string::npos);
  r = Modescope("audit " + dir.Path("tree") + " --format json --keep-going", dir);
  CHECK(r.code == 3);
  const auto j = nlohmann::json::parse(r.out);
  REQUIRE(j["skipped"].size() == 1);
  CHECK(j["skipped"][0]["reason"].get<std::string>().find("bad.txt:2:") != std::string::npos);
  REQUIRE(j["files"].size() == 1);
  CHECK(j["files"][0]["frame_step"] == 12);
  CHECK(j["total"]["rows"] == 3);
  CHECK(r.err.find("audit: skipped") != std::string::npos);
  // Given explicitly, the step is the user's: the 12-frame file is off a 10-frame grid.
  r = Modescope("audit " + dir.Path("tree/a/good.txt") + " --frame-step 10", dir);
  CHECK(r.code == 1);
  CHECK(r.err.find("off the 10-frame step grid") != std::string::npos);
}
