// The social share (analysis/social_share.h) on futures with known errors.
#include <catch2/catch.hpp>

#include "analysis/social_share.h"

using namespace modescope;

namespace {

// A window of `agents` standing still at x = a, starting at `start` in scene "s".
Window Standing(int agents, int start) {
  Window w;
  w.scene = "s";
  w.start_step = start;
  w.num_steps = 20;
  for (int a = 0; a < agents; ++a) {
    w.ped_ids.push_back(a);
    for (int t = 0; t < 20; ++t) {
      w.pos_m.insert(w.pos_m.end(), {static_cast<float>(a), 0.f});
      w.offset_m.insert(w.offset_m.end(), {0.f, 0.f});
    }
  }
  return w;
}

// Two samples: the truth shifted by `best` in y, and by 1 m; the single forecast shifted by `single`.
Futures Off(const Window& w, float best, float single) {
  Futures f;
  f.k = 2;
  f.agents = w.NumAgents();
  f.pred_steps = 12;
  for (float dy : {best, 1.f})
    for (int a = 0; a < f.agents; ++a)
      for (int t = 0; t < 12; ++t) f.pos_m.insert(f.pos_m.end(), {w.Pos(a, 8 + t, 0), w.Pos(a, 8 + t, 1) + dy});
  for (int a = 0; a < f.agents; ++a)
    for (int t = 0; t < 12; ++t) f.most_likely_m.insert(f.most_likely_m.end(), {w.Pos(a, 8 + t, 0), w.Pos(a, 8 + t, 1) + single});
  return f;
}

}  // namespace

TEST_CASE("Social share: alone minus modelled, per agent-window, with an interval over blocks of windows", "[analysis]") {
  // 40 windows one step apart: two blocks of 20 start steps.
  std::vector<Window> windows;
  for (int s = 0; s < 40; ++s) windows.push_back(Standing(2, s));
  std::vector<const Window*> ptrs;
  std::vector<Futures> modelled, alone;
  for (const Window& w : windows) {
    ptrs.push_back(&w);
    modelled.push_back(Off(w, 0.1f, 0.2f));
    // Alone the forecasts are worse by 0.2 m in the first block and 0.4 m in the second.
    const float worse = w.start_step < 20 ? 0.2f : 0.4f;
    alone.push_back(Off(w, 0.1f + worse, 0.2f + worse));
  }
  const SocialShare s = MeasureSocialShare(ptrs, modelled, alone, 8);
  CHECK(s.agents == 80);
  CHECK(s.blocks == 2);
  CHECK(s.min_ade.modelled == Approx(0.1));
  CHECK(s.min_fde.modelled == Approx(0.1));
  CHECK(s.ade_k1.modelled == Approx(0.2));
  CHECK(s.ade_k1.alone == Approx(0.5));
  CHECK(s.min_ade.diff == Approx(0.3));
  CHECK(s.fde_k1.diff == Approx(0.3));
  // Two blocks, one 0.2 and one 0.4: a resample of two blocks takes 0.2, 0.3 or 0.4.
  REQUIRE(s.min_ade.ci.valid);
  CHECK(s.min_ade.ci.lo == Approx(0.2));
  CHECK(s.min_ade.ci.hi == Approx(0.4));
  // The same futures alone and as modelled: no difference.
  const SocialShare none = MeasureSocialShare(ptrs, modelled, modelled, 8);
  CHECK(none.ade_k1.diff == 0);
  CHECK(none.ade_k1.ci.lo == 0);
  CHECK(none.ade_k1.ci.hi == 0);
}
