// The modes table's row reader under fuzzing (the other readers: readers_fuzz_test.cpp, which
// links no LibTorch; this one is analysis's).
#include <catch2/catch.hpp>

#include "analysis/mode_table.h"
#include "tests/fuzz/fuzz.h"

using namespace modescope;

TEST_CASE("Fuzz: the modes-table row reader survives 5000 mutations of real rows", "[fuzz]") {
  ModeRow r;
  r.scene = "crowds_zara01.txt";
  r.step = 80;
  r.frame = 800;
  r.agent = 17;
  r.neighbor = 18;
  r.probs = {0.1f, 0.2f, 0.7f};
  r.mode = 2;
  r.rel.distance_m = 1.25;
  r.rel.rel_speed_mps = 0.4;
  r.rel.scenario = Scenario::kB;
  r.interaction = 2;
  std::string line = CsvLine(ModeTableColumns(3), r);
  line.pop_back();  // the reader takes a line without its newline
  const test::Tally t = test::Fuzz(line, "modes.csv:2", 5000, 2, [](const std::string& s) {
    const ModeRow back = ParseModeCsv(s, 3, "modes.csv:2");
    REQUIRE(back.mode >= 0);
    REQUIRE(back.mode < 3);
    REQUIRE(back.interaction >= -1);
    REQUIRE(back.interaction < 6);
  });
  CHECK(t.refused > 0);
}
