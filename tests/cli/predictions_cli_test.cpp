// Any predictor's forecasts: sample --format csv, eval --predictions, and clear refusals.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/cli/run_modescope.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("CLI: a model's samples written as predictions score as the model does; bad files are refused", "[cli]") {
  test::TempDir dir;
  const std::string model = std::string(MODESCOPE_ASSETS_DIR) + "/models/zara1-v1.pt", data = test::ZaraTest();
  const std::string csv = dir.Path("pred.csv");
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --format csv --k 5 --out " + csv, dir).code == 0);
  Run r = Modescope("eval --predictions " + csv + " --test " + data + " --k 5 --json", dir);
  REQUIRE(r.code == 0);
  const auto p = nlohmann::json::parse(r.out)["sets"][0];
  r = Modescope("eval --model " + model + " --test " + data + " --k 5 --json", dir);
  REQUIRE(r.code == 0);
  const auto m = nlohmann::json::parse(r.out)["sets"][0];
  // Best of K in both conventions: the same numbers to the last bit (the file keeps every float).
  for (const char* key : {"windows", "agents", "ade_per_pedestrian", "fde_per_pedestrian", "ade_joint", "fde_joint"})
    CHECK(p[key] == m[key]);
  CHECK(p["left_out_windows"] == 0);

  // One window only: the rest are missing, an error naming one, unless --partial.
  const std::string one = dir.Path("one.csv");
  REQUIRE(Modescope("sample --model " + model + " --data " + data + " --frame 800 --format csv --k 3 --out " + one, dir).code == 0);
  r = Modescope("eval --predictions " + one + " --test " + data, dir);
  CHECK(r.code != 0);
  CHECK(r.err.find("no predictions for the window of crowds_zara01.txt") != std::string::npos);
  r = Modescope("eval --predictions " + one + " --test " + data + " --partial --json", dir);
  REQUIRE(r.code == 0);
  const auto part = nlohmann::json::parse(r.out)["sets"][0];
  CHECK(part["windows"] == 1);
  CHECK(part["left_out_windows"] == 601);

  // Bad rows: one line naming the file and the row.
  const std::string text = ReadAll(one);
  const size_t second = text.find('\n') + 1, third = text.find('\n', second) + 1;
  const std::string header = text.substr(0, second), row = text.substr(second, third - second), rest = text.substr(second);
  auto refused = [&](const std::string& content, const std::string& expect) {
    const std::string bad = dir.Path("bad.csv");
    test::WriteText(bad, content);
    const Run b = Modescope("eval --predictions " + bad + " --test " + data + " --partial", dir);
    INFO(expect << " <- " << b.err);
    CHECK(b.code != 0);
    CHECK(b.err.find(bad) != std::string::npos);
    CHECK(b.err.find(expect) != std::string::npos);
    CHECK(Lines(b.err) == 1);
  };
  refused(header + row + rest, "duplicate row");
  const size_t x_at = [&] {
    size_t at = 0;
    for (int c = 0; c < 5; ++c) at = row.find(',', at) + 1;
    return at;
  }();
  const std::string nan_row = row.substr(0, x_at) + "nan" + row.substr(row.find(',', x_at));
  refused(header + nan_row + rest.substr(row.size()), "x");
  refused("scene,obs_frame,agent,frame,x,y\n" + rest, "expected the header");
  refused(header + rest.substr(0, rest.rfind('\n', rest.size() - 2) + 1), "rows, expected");  // one position short
  refused(header + Replace(rest, "crowds_zara01.txt,800,", "crowds_zara01.txt,805,"), "no window of the data");
}
