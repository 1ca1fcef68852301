// The trajectory formats: round trips through every format keep frames, ids,
// positions and unknowns; each reader names the file and line at fault.
#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

#include "base/user_error.h"
#include "model/data/formats/trajectory_file.h"
#include "model/data/scene.h"
#include "tests/test_util.h"

using namespace modescope;
using test::Head;

namespace {

bool SameRows(const TrajectoryFile& a, const TrajectoryFile& b) {
  if (a.rows.size() != b.rows.size()) return false;
  for (size_t i = 0; i < a.rows.size(); ++i) {
    const TrajectoryRow &p = a.rows[i], &q = b.rows[i];
    if (p.frame != q.frame || p.ped != q.ped || p.known != q.known) return false;
    if (p.known && (p.x != q.x || p.y != q.y)) return false;  // exact: the writers print round-trip digits
  }
  return true;
}

std::string ErrorOf(const std::string& text, const std::string& path) {
  try {
    ReadTrajectory(text, path, FormatOf(path));
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("Formats: a real file survives every round trip exactly", "[data]") {
  // zara1's test file with an unknown row, as TrajNet's test files mark the rows to predict.
  std::string text = Head(test::EthUcyDir() + "/zara1/test/crowds_zara01.txt", 400);
  text += "99990\t7\t?\t?\n";
  const TrajectoryFile original = ReadTrajectory(text, "zara.txt", TrajectoryFormat::kText);
  REQUIRE(original.rows.size() == 401);
  CHECK_FALSE(original.rows.back().known);
  for (TrajectoryFormat f : {TrajectoryFormat::kText, TrajectoryFormat::kCsv, TrajectoryFormat::kNdjson}) {
    INFO(Name(f));
    const std::string written = WriteTrajectory(original, f);
    const TrajectoryFile back = ReadTrajectory(written, "x", f);
    CHECK(SameRows(original, back));
    // And twice: the written text is a fixed point.
    CHECK(WriteTrajectory(back, f) == written);
  }
  // obsmat has no unknowns: the known rows round trip; an unknown one is refused.
  TrajectoryFile known = original;
  known.rows.pop_back();
  CHECK(SameRows(known, ReadTrajectory(WriteTrajectory(known, TrajectoryFormat::kObsmat), "obsmat.txt", TrajectoryFormat::kObsmat)));
  CHECK_THROWS_AS(WriteTrajectory(original, TrajectoryFormat::kObsmat), UserError);
}

TEST_CASE("Formats: TrajNet++ ndjson keeps its scene records and reads its tracks", "[data]") {
  const std::string nd =
      "{\"scene\": {\"id\": 0, \"p\": 1, \"s\": 0, \"e\": 20, \"fps\": 2.5, \"tag\": [3, [1]]}}\n"
      "{\"track\": {\"f\": 0, \"p\": 1, \"x\": 1.25, \"y\": -0.5}}\n"
      "{\"track\": {\"f\": 10, \"p\": 1, \"x\": 1.5, \"y\": -0.25, \"prediction_number\": 0}}\n"
      "{\"track\": {\"f\": 10, \"p\": 2, \"x\": null, \"y\": null}}\n";
  const TrajectoryFile f = ReadTrajectory(nd, "scenes.ndjson", FormatOf("scenes.ndjson"));
  REQUIRE(f.rows.size() == 3);
  CHECK(f.rows[1].frame == 10);
  CHECK(f.rows[1].x == 1.5);
  CHECK_FALSE(f.rows[2].known);
  REQUIRE(f.scenes.size() == 1);
  CHECK(f.scenes[0].before_row == 0);
  const TrajectoryFile back = ReadTrajectory(WriteTrajectory(f, TrajectoryFormat::kNdjson), "x.ndjson", TrajectoryFormat::kNdjson);
  CHECK(SameRows(f, back));
  REQUIRE(back.scenes.size() == 1);
  CHECK(back.scenes[0].json == f.scenes[0].json);
  // A scene loaded from it skips the unknown row.
  const Scene s = ParseScene(nd, "scenes.ndjson");
  CHECK(s.rows == 2);
  CHECK(s.tracks.size() == 1);
}

TEST_CASE("Formats: obsmat and CSV read their own columns", "[data]") {
  // ETH's obsmat: frame ped pos_x pos_z pos_y v_x v_z v_y.
  const TrajectoryFile o = ReadTrajectory("780 1 8.456 0 3.588 0.5 0 -0.1\n786 1 8.6 0 3.5 0.5 0 -0.1\n", "obsmat.txt",
                                          FormatOf("obsmat.txt"));
  REQUIRE(o.rows.size() == 2);
  CHECK(o.rows[0].x == 8.456);
  CHECK(o.rows[0].y == 3.588);
  // CSV: columns found by name, in any order, others ignored; an empty position is unknown.
  const TrajectoryFile c = ReadTrajectory("y,agent_id,x,frame,speed\n2.5,4,1.5,20,0.3\n,4,,30,0\n", "my.csv", FormatOf("my.csv"));
  REQUIRE(c.rows.size() == 2);
  CHECK(c.rows[0].frame == 20);
  CHECK(c.rows[0].ped == 4);
  CHECK(c.rows[0].x == 1.5);
  CHECK(c.rows[0].y == 2.5);
  CHECK_FALSE(c.rows[1].known);
  CHECK(FormatOf("any.txt", "csv") == TrajectoryFormat::kCsv);
  CHECK_THROWS_AS(FormatOf("any.txt", "parquet"), UserError);
}

TEST_CASE("Formats: bad input names the file and line", "[data]") {
  CHECK(ErrorOf("0 1 2 3\n10 1 ? 3\n", "t.txt") == "t.txt:2: expected both coordinates or both \"?\"");
  CHECK(ErrorOf("1 2 3 4 5 6 7\n", "obsmat.txt") ==
        "obsmat.txt:1: expected 8 columns (frame ped pos_x pos_z pos_y v_x v_z v_y), found 7");
  CHECK(ErrorOf("frame,x,y\n1,2,3\n", "a.csv").rfind("a.csv:1: expected a header naming the columns frame, ped, x and y", 0) == 0);
  CHECK(ErrorOf("frame,ped,x,y\n1,2,3\n", "a.csv") == "a.csv:2: expected 4 fields as in the header, found 3");
  CHECK(ErrorOf("frame,ped,x,y\n1,2,abc,3\n", "a.csv") == "a.csv:2: column x: expected a number, found \"abc\"");
  CHECK(ErrorOf("{\"track\": {\"f\": 0, \"p\": 1, \"x\": 1}}\n", "a.ndjson") == "a.ndjson:1: track record lacks \"y\"");
  CHECK(ErrorOf("{\"track\": {\"f\": 0, \"p\": 1, \"x\": 1, \"y\": 2}}\nnot json\n", "a.ndjson") ==
        "a.ndjson:2: expected one JSON object per line (TrajNet++ ndjson)");
  CHECK(ErrorOf("{\"track\": {\"f\": -5, \"p\": 1, \"x\": 1, \"y\": 2}}\n", "a.ndjson") ==
        "a.ndjson:1: column f: frame id out of range [0, 2e9], found \"-5\"");
}

TEST_CASE("Formats: a leading UTF-8 byte-order mark is skipped in every format and by LoadScene", "[data]") {
  test::TempDir dir;
  const std::string text = Head(test::EthUcyDir() + "/zara1/test/crowds_zara01.txt", 200);
  const TrajectoryFile plain = ReadTrajectory(text, "z.txt", TrajectoryFormat::kText);
  REQUIRE(plain.rows.size() > 100);
  for (const auto& [name, format] : std::vector<std::pair<std::string, TrajectoryFormat>>{
           {"z.txt", TrajectoryFormat::kText}, {"z.csv", TrajectoryFormat::kCsv}, {"z.ndjson", TrajectoryFormat::kNdjson}}) {
    INFO(name);
    const std::string path = dir.Path(name);
    std::ofstream(path, std::ios::binary) << "\xEF\xBB\xBF" << WriteTrajectory(plain, format);
    const Scene bom = LoadScene(path);
    const Scene ref = ParseScene(WriteTrajectory(plain, format), path);
    CHECK(bom.rows == ref.rows);
    CHECK(bom.rows == static_cast<long>(plain.rows.size()));
    CHECK(bom.first_frame == ref.first_frame);
  }
  // A byte-order mark anywhere else is still not text.
  const std::string inside = dir.Path("inside.txt");
  std::ofstream(inside, std::ios::binary) << text.substr(0, 40) << "\xEF\xBB\xBF" << text.substr(40);
  CHECK_THROWS_WITH(LoadScene(inside), Catch::Contains("binary data (byte 0xef)"));
}
