#include <catch2/catch.hpp>

#include "base/user_error.h"
#include "model/data/scene.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

// The message of the UserError that parsing `text` as "bad.txt" throws.
std::string ParseError(const std::string& text, int frame_step = 0) {
  try {
    SceneOptions o;
    o.frame_step = frame_step;
    ParseScene(text, "bad.txt", o);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("Scene: tabs, spaces, 780 and 780.0, LF and CRLF read the same", "[data]") {
  const std::string tabs = "780\t1\t1.5\t2.0\n790\t1\t2.0\t2.5\n790\t2\t-3\t4\n";
  const std::string mixed = "780.0 1.0  1.5 2.0\r\n790.0\t1.0 2.0\t2.5\r\n 790   2.0 -3 4\r\n";
  const Scene a = ParseScene(tabs, "a.txt");
  const Scene b = ParseScene(mixed, "b.txt");
  for (const Scene* s : {&a, &b}) {
    REQUIRE(s->rows == 3);
    REQUIRE(s->first_frame == 780);
    REQUIRE(s->num_steps == 2);
    REQUIRE(s->tracks.size() == 2);
    CHECK(s->tracks[0].ped_id == 1);
    CHECK(s->tracks[0].steps == std::vector<int>{0, 1});
    CHECK(s->tracks[0].pos_m[1].x() == Approx(2.0));
    // Offsets: displacement since the previous step, 0 at the first.
    CHECK(s->tracks[0].offset_m[0].norm() == 0.0);
    CHECK(s->tracks[0].offset_m[1].x() == Approx(0.5));
    CHECK(s->tracks[0].offset_m[1].y() == Approx(0.5));
    CHECK(s->tracks[1].steps == std::vector<int>{1});
    CHECK(s->present[1].size() == 2);
  }
}

TEST_CASE("Scene: unsorted rows are sorted onto the grid; a gap restarts offsets", "[data]") {
  const Scene s = ParseScene("30 7 3 0\n0 7 0 0\n10 7 1 0\n", "u.txt");
  REQUIRE(s.tracks.size() == 1);
  CHECK(s.tracks[0].steps == std::vector<int>{0, 1, 3});
  CHECK(s.tracks[0].offset_m[1].x() == Approx(1.0));
  CHECK(s.tracks[0].offset_m[2].x() == 0.0);  // step 2 missing: no displacement known
  CHECK(s.FrameOfStep(3) == 30);
  CHECK(s.TimeOfStep_s(3) == Approx(1.2));
}

TEST_CASE("Scene: each kind of bad input names file and line", "[data]") {
  CHECK(ParseError("") == "bad.txt:1: empty file, expected rows `frame ped x y`");
  CHECK(ParseError("\n\n") == "bad.txt:1: empty file, expected rows `frame ped x y`");
  CHECK(ParseError("0 1 2 3\n10 1 2\n") == "bad.txt:2: expected 4 columns (frame ped x y), found 3");
  CHECK(ParseError("0 1 2 3 4\n") == "bad.txt:1: expected 4 columns (frame ped x y), found 5");
  CHECK(ParseError("0 1 2 3\n10 1 abc 3\n") == "bad.txt:2: column 3: expected a number, found \"abc\"");
  CHECK(ParseError("0 1 2 3x\n") == "bad.txt:1: column 4: expected a number, found \"3x\"");
  CHECK(ParseError("0 1 nan 3\n") == "bad.txt:1: column 3: expected a finite number, found \"nan\"");
  CHECK(ParseError("0 1 2 -inf\n") == "bad.txt:1: column 4: expected a finite number, found \"-inf\"");
  CHECK(ParseError("0 1 2 1e999\n") == "bad.txt:1: column 4: value out of range, found \"1e999\"");
  CHECK(ParseError("0 1 2 30000\n") == "bad.txt:1: column 4: coordinate out of range (|v| <= 10000 m), found 30000");
  CHECK(ParseError("-10 1 2 3\n") == "bad.txt:1: column 1: frame id out of range [0, 2e9], found \"-10\"");
  CHECK(ParseError("0 1.5 2 3\n") == "bad.txt:1: column 2: expected an integer pedestrian id, found \"1.5\"");
  CHECK(ParseError("0 1 2 3\n10 1 2 3\n0 1 5 5\n") ==
        "bad.txt:3: duplicate (frame 0, pedestrian 1), first at line 1");
  CHECK(ParseError("0 1 2 3\n15 2 2 3\n", 10) == "bad.txt:2: frame id 15 is off the 10-frame step grid (first frame 0)");
  CHECK(ParseError(std::string("0 1 2 3\n\x89PNG\x00\x01", 14)) ==
        "bad.txt:2: binary data (byte 0x89), expected text rows `frame ped x y`");
  CHECK(ParseError(std::string("0 1 2\x00 3\n", 10)) ==
        "bad.txt:1: binary data (byte 0x00), expected text rows `frame ped x y`");
}

TEST_CASE("Scene: missing file and folder errors", "[data]") {
  test::TempDir dir;
  CHECK_THROWS_WITH(LoadScene(dir.Path("nope.txt")), dir.Path("nope.txt") + ": no such file");
  CHECK_THROWS_WITH(LoadScene(dir.Path()), dir.Path() + ": is a folder, expected a trajectory file");
  CHECK_THROWS_WITH(ListSceneFiles(dir.Path("missing")), dir.Path("missing") + ": no such file or folder");
  CHECK_THROWS_WITH(ListSceneFiles(dir.Path()), dir.Path() + ": folder holds no trajectory file (.txt, .ndjson or .csv)");
  test::WriteText(dir.Path("b/one.txt"), "0 1 0 0\n");
  test::WriteText(dir.Path("a/two.txt"), "0 1 0 0\n");
  test::WriteText(dir.Path(".hidden/three.txt"), "garbage\n");
  test::WriteText(dir.Path("README.md"), "not data\n");
  CHECK(ListSceneFiles(dir.Path()) == std::vector<std::string>{dir.Path("a/two.txt"), dir.Path("b/one.txt")});
}

TEST_CASE("Scene: a shipped file matches the data README's statistics", "[data]") {
  const Scene s = LoadScene(test::EthUcyDir() + "/eth/test/biwi_eth.txt");
  CHECK(s.rows == 5492);
  CHECK(s.tracks.size() == 360);
  CHECK(s.first_frame == 780);
  CHECK(s.FrameOfStep(s.num_steps - 1) == 12380);
  long busy = 0;
  size_t most = 0;
  for (const auto& p : s.present) {
    busy += !p.empty();
    most = std::max(most, p.size());
  }
  CHECK(busy == 876);  // distinct frame ids
  CHECK(most == 27);   // max per frame
}

TEST_CASE("Scene: the frame step is found from the data unless given", "[data]") {
  // Stanford Drone in TrajNet steps by 12 frames, PETS by 2, ETH/UCY by 10.
  CHECK(ParseScene("0 1 0 0\n12 1 1 0\n36 1 2 0\n", "sdd.txt").options.frame_step == 12);
  CHECK(ParseScene("4 1 0 0\n6 1 1 0\n", "pets.txt").options.frame_step == 2);
  const Scene s = ParseScene("780 1 0 0\n790 1 1 0\n800 2 1 1\n", "eth.txt");
  CHECK(s.options.frame_step == 10);
  CHECK(s.num_steps == 3);
  CHECK(s.FrameOfStep(2) == 800);
  // A gap of 24 frames in a 12-frame file is two steps, not a new grid.
  CHECK(ParseScene("0 1 0 0\n12 1 1 0\n36 1 2 0\n", "sdd.txt").tracks[0].steps == std::vector<int>{0, 1, 3});
  // One frame only: ETH/UCY's step.
  CHECK(ParseScene("5 1 0 0\n5 2 1 0\n", "one.txt").options.frame_step == 10);
  // Given explicitly, a frame off that grid is an error naming the line.
  CHECK(ParseError("0 1 0 0\n12 1 1 0\n", 10) == "bad.txt:2: frame id 12 is off the 10-frame step grid (first frame 0)");
  // A far frame on a 1-frame grid would need billions of steps: refused, naming the line.
  CHECK(ParseError("0 1 0 0\n1 1 1 0\n2000000000 1 1 0\n").find("bad.txt:3: frame id 2000000000 is more than") == 0);
}
