// The one writer every layer uses: whole files or none, and a clear line naming the path.
#include "base/atomic_file.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "base/read_file.h"
#include "base/user_error.h"
#include "tests/test_util.h"

using namespace modescope;
namespace fs = std::filesystem;

namespace {

// The names in a folder, so a test can see that no temporary was left behind.
std::vector<std::string> Names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("Atomic file: written whole under its name, its temporary gone", "[base]") {
  test::TempDir dir;
  const std::string path = dir.Path("table.csv");
  WriteFileAtomically(path, "a,b\n1,2\n");
  CHECK(ReadWholeFile(path) == "a,b\n1,2\n");
  WriteFileAtomically(path, "replaced\n");
  CHECK(ReadWholeFile(path) == "replaced\n");
  CHECK(Names(dir.Path()) == std::vector<std::string>{"table.csv"});
  // The temporary keeps the extension (tools pick a format by it) and sits beside the target.
  const std::string tmp = TemporaryPathFor(path);
  CHECK(fs::path(tmp).parent_path() == fs::path(path).parent_path());
  CHECK(fs::path(tmp).extension() == ".csv");
  CHECK(tmp.find(".tmp-") != std::string::npos);
}

TEST_CASE("Atomic file: a missing folder is one line naming the path", "[base]") {
  test::TempDir dir;
  const std::string path = dir.Path("no/such/folder/out.json");
  CHECK_THROWS_AS(WriteFileAtomically(path, "{}"), UserError);
  CHECK_THROWS_WITH(WriteFileAtomically(path, "{}"), Catch::Contains(path) && Catch::Contains("does not exist"));
}

TEST_CASE("Atomic file: streamed, nothing lands until Commit; abandoned, nothing is left", "[base]") {
  test::TempDir dir;
  const std::string path = dir.Path("modes.csv");
  {
    AtomicFile f(path);
    f.stream() << "header\n";
    CHECK_FALSE(fs::exists(path));
    CHECK(Names(dir.Path()).size() == 1);  // only the temporary
  }
  CHECK(Names(dir.Path()).empty());
  AtomicFile f(path);
  for (int i = 0; i < 1000; ++i) f.stream() << i << "\n";
  f.Commit();
  const std::string text = ReadWholeFile(path);
  CHECK(text.substr(0, 4) == "0\n1\n");
  CHECK(text.size() == 3890);  // 10*2 + 90*3 + 900*4 bytes
  CHECK(Names(dir.Path()) == std::vector<std::string>{"modes.csv"});
}

TEST_CASE("Read file: the bytes, or one line saying why not", "[base]") {
  test::TempDir dir;
  const std::string bytes("a\0b\r\nc", 6);
  const std::string path = test::WriteText(dir.Path("x.bin"), bytes);
  CHECK(ReadWholeFile(path) == bytes);
  CHECK_THROWS_WITH(ReadWholeFile(dir.Path("missing.txt"), "the homography file"),
                    Catch::Contains("missing.txt: cannot read the homography file") && Catch::Contains("No such file"));
  CHECK_THROWS_WITH(ReadWholeFile(dir.Path()), Catch::Contains("it is a folder"));
}
