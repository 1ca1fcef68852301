#pragma once
// Writes rendered images through OpenCV, atomically (temporary name, then rename).
#include <string>

#include "renderer/image.h"

namespace modescope {

// Writes `image` as PNG (or any still format OpenCV knows by extension).
// Throws UserError naming the path when it cannot be written.
void WriteImage(const std::string& path, const Image& image);

// The same PNG bytes in memory (the Python module's Jupyter display).
std::string EncodePng(const Image& image);

// Reads an image back as RGBA (used by tests and contact sheets).
Image ReadImage(const std::string& path);

}  // namespace modescope
