// Commands that write several files publish them together or not at all.
#include "base/output_folder.h"

#include <catch2/catch.hpp>
#include <filesystem>

#include "base/atomic_file.h"
#include "base/read_file.h"
#include "base/user_error.h"
#include "tests/test_util.h"

using namespace modescope;
namespace fs = std::filesystem;

TEST_CASE("Output folder: a new folder appears whole at Commit, never in part", "[base]") {
  test::TempDir dir;
  const std::string out = dir.Path("stats");
  {
    OutputFolder folder(out);
    WriteFileAtomically(folder.File("stats.md"), "# Mode statistics\n");
    fs::create_directories(folder.File("gallery"));
    WriteFileAtomically(folder.File("gallery/gallery.json"), "{}\n");
    CHECK_FALSE(fs::exists(out));
    folder.Commit();
  }
  CHECK(ReadWholeFile(out + "/stats.md") == "# Mode statistics\n");
  CHECK(ReadWholeFile(out + "/gallery/gallery.json") == "{}\n");
  // Nothing but the folder itself beside it.
  CHECK(std::distance(fs::directory_iterator(dir.Path()), fs::directory_iterator()) == 1);
}

TEST_CASE("Output folder: a failure part way leaves no folder and no staging", "[base]") {
  test::TempDir dir;
  const std::string out = dir.Path("report");
  try {
    OutputFolder folder(out);
    WriteFileAtomically(folder.File("index.html"), "<html>");
    throw UserError("disk full, say");
  } catch (const UserError&) {
  }
  CHECK_FALSE(fs::exists(out));
  CHECK(fs::is_empty(dir.Path()));
}

TEST_CASE("Output folder: into an existing folder, its other files are kept and ours replaced", "[base]") {
  test::TempDir dir;
  const std::string out = dir.Path("mine");
  test::WriteText(out + "/notes.txt", "the user's own\n");
  test::WriteText(out + "/stats.md", "old\n");
  test::WriteText(out + "/gallery/old-sheet.png", "old sheet\n");
  {
    OutputFolder failed(out);  // abandoned: the folder is as it was
    WriteFileAtomically(failed.File("stats.md"), "never\n");
  }
  CHECK(ReadWholeFile(out + "/stats.md") == "old\n");
  OutputFolder folder(out);
  WriteFileAtomically(folder.File("stats.md"), "new\n");
  fs::create_directories(folder.File("gallery"));
  WriteFileAtomically(folder.File("gallery/mode-1.png"), "sheet\n");
  folder.Commit();
  CHECK(ReadWholeFile(out + "/notes.txt") == "the user's own\n");
  CHECK(ReadWholeFile(out + "/stats.md") == "new\n");
  CHECK(fs::exists(out + "/gallery/mode-1.png"));
  CHECK_FALSE(fs::exists(out + "/gallery/old-sheet.png"));  // a folder of ours is replaced whole
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"gallery", "notes.txt", "stats.md"});
}

TEST_CASE("Output folder: a file where the folder should be is one line", "[base]") {
  test::TempDir dir;
  const std::string path = test::WriteText(dir.Path("taken"), "x");
  CHECK_THROWS_WITH(OutputFolder(path), Catch::Contains("taken: exists and is not a folder"));
  CHECK_THROWS_WITH(OutputFolder(dir.Path("no/parent/out")), Catch::Contains("does not exist"));
}
