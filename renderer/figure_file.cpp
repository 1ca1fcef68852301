#include "renderer/figure_file.h"

#include <algorithm>
#include <filesystem>

#include "base/atomic_file.h"
#include "renderer/image_sink.h"
#include "renderer/pdf_canvas.h"
#include "renderer/raster_canvas.h"
#include "renderer/svg_canvas.h"

namespace modescope {

FigureFormat FigureFormatOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".svg") return FigureFormat::kSvg;
  if (ext == ".pdf") return FigureFormat::kPdf;
  return FigureFormat::kRaster;
}

void WriteFigure(const std::string& path, int width, int height, float scale, const std::function<void(Canvas&)>& draw) {
  switch (FigureFormatOf(path)) {
    case FigureFormat::kSvg: {
      SvgCanvas canvas(width, height);
      draw(canvas);
      WriteFileAtomically(path, canvas.Finish());
      return;
    }
    case FigureFormat::kPdf: {
      PdfCanvas canvas(width, height);
      draw(canvas);
      WriteFileAtomically(path, canvas.Finish());
      return;
    }
    case FigureFormat::kRaster: {
      RasterCanvas canvas(width, height, scale);
      draw(canvas);
      WriteImage(path, canvas.Finish());
      return;
    }
  }
}

}  // namespace modescope
