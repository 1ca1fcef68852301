#pragma once
// Writes rendered images through OpenCV, atomically (temporary name, then rename).
#include <string>

#include "renderer/image.h"

namespace modescope {

// Writes `image` as PNG (or any still format OpenCV knows by extension).
// Throws std::runtime_error naming the path when it cannot be written.
void WriteImage(const std::string& path, const Image& image);

// Writes `bytes` to `path` through a temporary name beside it, then renames; a failure
// (disk full, no folder) leaves nothing and throws std::runtime_error naming the path.
void WriteOutputFile(const std::string& path, const std::string& bytes);

// The temporary name a sink writes before renaming onto `path`: same folder and
// extension (OpenCV picks the codec by extension), a ".tmp-<pid>" infix.
std::string TemporaryPathBeside(const std::string& path);

// Reads an image back as RGBA (used by tests and contact sheets).
Image ReadImage(const std::string& path);

}  // namespace modescope
