#pragma once
// Helpers shared by the tests: a fresh temporary folder per test, small files.
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace modescope::test {

// A new empty folder under the system temp dir, removed when it goes out of scope.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("modescope-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string Path(const std::string& name = "") const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::string WriteText(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::string EthUcyDir() { return std::string(MODESCOPE_ASSETS_DIR) + "/data/eth_ucy"; }

}  // namespace modescope::test
