// The one place processes start (model/distributed/launch.h): a child's arguments go as argv, with
// no shell between, and its output and exit status come back as given.
#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "base/user_error.h"
#include "model/distributed/launch.h"
#include "tests/test_util.h"

using namespace modescope;

TEST_CASE("Launch: a child's argv arrives as given, its output goes where asked, its status comes back", "[model]") {
  const test::TempDir dir;
  const std::string out = dir.Path("out.txt");
  // Quotes, spaces and a shell's specials are plain characters of one argument.
  const std::string tricky = "a 'b' \"c\" $HOME; `x` > y";
  CHECK(RunProgram("/usr/bin/printf", {"%s|", tricky, "two"}, out) == 0);
  CHECK(test::Slurp(out) == tricky + "|two|");
  CHECK(!std::filesystem::exists(dir.Path("y")));
  // stdout and stderr into the file, or stdout alone; the exit status as the child gave it.
  CHECK(RunProgram("/bin/sh", {"-c", "echo out; echo err >&2; exit 3"}, out) == 3);
  CHECK(test::Slurp(out) == "out\nerr\n");
  CHECK(RunProgram("/bin/sh", {"-c", "echo out; echo 'launch_test: the child kept its stderr' >&2"}, out, true) == 0);
  CHECK(test::Slurp(out) == "out\n");
  // Killed by a signal: 128 + the signal, as a shell reports it.
  CHECK(RunProgram("/bin/sh", {"-c", "kill -9 $$"}, "/dev/null") == 128 + 9);
  // A program that is not there is one clear line.
  CHECK_THROWS_WITH(RunProgram(dir.Path("none"), {}, "/dev/null"), Catch::Contains("cannot start " + dir.Path("none")));
}
