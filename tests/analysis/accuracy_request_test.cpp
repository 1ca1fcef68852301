// One check of an accuracy request for `eval` and Python's `evaluate` (analysis/accuracy_table.h), each
// naming the option at fault in its own style.
#include <catch2/catch.hpp>

#include "analysis/accuracy_table.h"
#include "base/user_error.h"
#include "model/data/shipped_sets.h"

using namespace modescope;

TEST_CASE("accuracy request: one check, the caller's option names", "[analysis]") {
  const OptionStyle cli{true}, python{false};
  AccuracyRequest ok;
  ok.targets.push_back({"zara1", "test", "x", "m.pt"});
  CHECK_NOTHROW(ok.Check(cli));
  auto fails = [](AccuracyRequest r, const OptionStyle& style) {
    try {
      r.Check(style);
    } catch (const UserError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  AccuracyRequest r = ok;
  r.k = 0;
  CHECK(fails(r, cli) == "--k: expected at least 1 sample, got 0");
  CHECK(fails(r, python) == "k: expected at least 1 sample, got 0");
  r = ok;
  r.targets[0].set = "zara3";
  CHECK(fails(r, cli) == "--set: expected eth, hotel, univ, zara1 or zara2, got \"zara3\"");
  r = ok;
  r.targets[0].split = "dev";
  CHECK(fails(r, python) == "split: expected test, val or train, got \"dev\"");
  r = ok;
  r.baseline = "cv";
  r.alone = true;
  CHECK(fails(r, cli) == "--alone: needs --model (it leaves out the model's own edges)");
  CHECK(fails(r, python) == "alone: needs model= (it leaves out the model's own edges)");
  r = ok;
  r.partial = true;
  CHECK(fails(r, cli) == "--partial: needs --predictions FILE");
  r.predictions = "p.csv";
  CHECK_NOTHROW(r.Check(cli));
  r = ok;
  r.heading_sigma_deg = -1;
  CHECK(fails(r, python) == "heading_sigma: expected a non-negative angle in degrees");
  r = ok;
  r.targets[0] = {"-", "my/folder", "my/folder", "m.pt"};  // the user's own folder: no set or split to check
  CHECK_NOTHROW(r.Check(cli));
  // The one list of the shipped sets.
  CHECK(ShippedSets().size() == 5);
  CHECK(IsShippedSet("univ"));
  CHECK(!IsShippedSet("zara3"));
  CHECK(ShippedSetsText() == "eth, hotel, univ, zara1 or zara2");
}
