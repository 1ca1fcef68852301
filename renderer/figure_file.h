#pragma once
// One drawing, written as the file's extension asks: .svg and .pdf as vector
// graphics, anything else (.png, .jpg) as pixels at `scale`.
#include <functional>
#include <string>

#include "renderer/canvas.h"

namespace modescope {

enum class FigureFormat { kRaster, kSvg, kPdf };

FigureFormat FigureFormatOf(const std::string& path);

// Draws `draw` once on the backend for `path` (width x height pixels or points)
// and writes the file atomically. Throws UserError naming the path.
void WriteFigure(const std::string& path, int width, int height, float scale,
                 const std::function<void(Canvas&)>& draw);

}  // namespace modescope
