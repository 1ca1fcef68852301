#include "base/read_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "base/user_error.h"

namespace modescope {

std::string ReadWholeFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw UserError(path + ": cannot read " + what + " (it is a folder)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UserError(path + ": cannot read " + what + " (" + std::strerror(errno) + ")");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw UserError(path + ": cannot read " + what + " (read error)");
  return bytes;
}

std::string WithoutByteOrderMark(std::string text) {
  if (text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
  return text;
}

std::string ReadTextFile(const std::string& path, const std::string& what) {
  return WithoutByteOrderMark(ReadWholeFile(path, what));
}

}  // namespace modescope
