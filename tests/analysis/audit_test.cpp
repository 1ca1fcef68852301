#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "analysis/audit.h"
#include "tests/test_util.h"

using namespace modescope;

namespace {

// One file, 0.4 s steps: ped 1 walks +1 m/step in x for 6 steps then jumps 4 m
// (10 m/s, a teleport); ped 2 stands still at (0.1, 0); ped 3 walks beside ped 1
// 1.5 m away and leaves the grid for steps 3..4 (a track gap).
std::string SyntheticScene() {
  std::string t;
  for (int s = 0; s < 7; ++s) {
    const double x = s < 6 ? s : 5 + 4;
    t += std::to_string(s * 10) + " 1 " + std::to_string(x) + " 0\n";
    t += std::to_string(s * 10) + " 2 0.1 0\n";
    if (s < 3 || s > 4) t += std::to_string(s * 10) + " 3 " + std::to_string(s) + " 1.5\n";
  }
  return t;
}

}  // namespace

TEST_CASE("Audit: hand-counted statistics and warnings of a synthetic scene", "[audit]") {
  test::TempDir dir;
  test::WriteText(dir.Path("split/scene.txt"), SyntheticScene());
  AuditOptions o;
  o.teleport_mps = 6.0;
  o.collision_m = 0.2;
  const AuditReport r = Audit({dir.Path()}, o);
  REQUIRE(r.files.size() == 1);
  const AuditSummary& f = r.files[0];
  CHECK(f.rows == 7 + 7 + 5);
  CHECK(f.pedestrians == 3);
  CHECK(f.steps == 7);
  CHECK(f.time_span_s == Approx(6 * 0.4));
  CHECK(f.track_len.min == 5);
  CHECK(f.track_len.max == 7);
  CHECK(f.teleports == 1);
  CHECK(f.never_moving == 1);
  CHECK(f.track_gaps == 1);
  // Ped 1 at step 0 is at (0,0), 0.1 m from ped 2: the only near-collision.
  CHECK(f.near_collisions == 1);
  // Speeds: ped 1 five steps of 2.5 m/s and one of 10; ped 2 six of 0; ped 3 two + one of 2.5.
  CHECK(f.speed.n == 6 + 6 + 3);
  CHECK(f.speed.max == Approx(10.0));
  CHECK(f.speed.median == Approx(2.5));
  CHECK(f.people.max == 3);
  CHECK(f.people.mean == Approx(19.0 / 7));
  // Efficiency is 1 for straight walkers (ped 1, ped 3); ped 2 never moves.
  CHECK(f.efficiency.n == 2);
  CHECK(f.efficiency.min == Approx(1.0));
  // Warnings name file, frame and pedestrian.
  bool teleport_listed = false;
  for (const AuditWarning& w : f.warnings) {
    if (w.kind == "teleport") {
      teleport_listed = true;
      CHECK(w.frame == 60);
      CHECK(w.ped == 1);
      CHECK(w.file == dir.Path("split/scene.txt"));
      CHECK(w.value == Approx(10.0));
    }
  }
  CHECK(teleport_listed);
  CHECK(f.windows.full == 0);  // nobody lasts 20 steps
}

TEST_CASE("Audit: splits and total add up; JSON has the documented keys", "[audit]") {
  const AuditReport r = Audit({test::EthUcyDir() + "/zara1"});
  REQUIRE(r.splits.size() == 3);
  long rows = 0;
  for (const auto& s : r.splits) rows += s.rows;
  CHECK(rows == 56201 + 13074 + 5153);
  CHECK(r.total.rows == rows);
  const auto j = nlohmann::json::parse(FormatAuditJson(r));
  REQUIRE(j["files"].size() == 15);
  for (const auto& f : j["files"]) {
    for (const char* key : {"rows", "pedestrians", "steps", "windows"}) CHECK(f.contains(key));
    CHECK(f["windows"].contains("full"));
    CHECK(f["windows"].contains("min2"));
    CHECK(f["windows"].contains("count"));
  }
  // zara1/test/crowds_zara01.txt: README row and window counts.
  bool found = false;
  for (const auto& f : j["files"]) {
    if (f["name"].get<std::string>().find("zara1/test/crowds_zara01.txt") == std::string::npos) continue;
    found = true;
    CHECK(f["rows"] == 5153);
    CHECK(f["pedestrians"] == 148);
    CHECK(f["steps"] == 872);
    CHECK(f["frame_gaps"]["count"] == 3);
    CHECK(f["windows"]["count"] == 602);
    CHECK(f["people_per_frame"]["max"] == 20);
  }
  CHECK(found);
  const std::string md = FormatAuditMarkdown(r);
  CHECK(md.find("## Per split") != std::string::npos);
  CHECK(md.find("| 2356 / 2253 / 602 |") != std::string::npos);
}
