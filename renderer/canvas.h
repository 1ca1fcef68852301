#pragma once
// The one drawing interface of every view and chart: 2D shapes and text in
// pixel coordinates (origin top-left, y down). A view is written once against
// it; the backends decide the output: raster_canvas.h (OSMesa, antialiased
// pixels), svg_canvas.h (SVG, text as text), pdf_canvas.h (Cairo PDF).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "renderer/image.h"

namespace modescope {

struct Color {
  float r = 0, g = 0, b = 0, a = 1;  // 0..1, straight (not premultiplied) alpha
  Color WithAlpha(float alpha) const { return {r, g, b, alpha}; }
  static Color Rgb(int r, int g, int b, float a = 1.0f) { return {r / 255.0f, g / 255.0f, b / 255.0f, a}; }
};

using Vec2 = Eigen::Vector2f;

// The font the renderer uses when none is given (found at build time).
std::string DefaultFontPath();
// The family name of that font, as vector outputs name it.
std::string DefaultFontFamily();

class Canvas {
 public:
  virtual ~Canvas() = default;

  // The drawing size in pixels (a vector page's size in points).
  virtual int width() const = 0;
  virtual int height() const = 0;

  // Starts a new frame filled with `background`; earlier commands are dropped.
  virtual void Clear(const Color& background) = 0;

  virtual void FillRect(Vec2 top_left, Vec2 bottom_right, const Color& c) = 0;
  virtual void StrokeRect(Vec2 top_left, Vec2 bottom_right, float width_px, const Color& c);
  virtual void FillDisc(Vec2 center, float radius_px, const Color& c) = 0;
  virtual void StrokeDisc(Vec2 center, float radius_px, float width_px, const Color& c) = 0;
  // A polyline of any width with round joins and caps.
  virtual void DrawPolyline(const std::vector<Vec2>& pts, float width_px, const Color& c) = 0;
  virtual void DrawDashedPolyline(const std::vector<Vec2>& pts, float width_px, float dash_px, float gap_px,
                                  const Color& c) = 0;
  // A shaft and a filled triangular head at `to`.
  virtual void DrawArrow(Vec2 from, Vec2 to, float width_px, float head_px, const Color& c);
  virtual void FillPolygon(const std::vector<Vec2>& convex, const Color& c) = 0;
  // An RGBA image stretched over the rectangle, at `opacity`.
  virtual void DrawImage(const Image& image, Vec2 top_left, Vec2 size, float opacity) = 0;

  // Text (UTF-8) with its baseline starting at `origin`; size is the pixel height of the em.
  virtual void DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c) = 0;
  // Width in pixels of `text` at `size_px`.
  virtual float TextWidth(const std::string& text, float size_px) = 0;

  // Names what the shapes drawn next show ("agents", "edges", "legend"); vector
  // outputs group them under that name (an SVG class) so they can be found and
  // restyled; raster outputs ignore it. Empty: no group.
  virtual void BeginLayer(const std::string& name) { (void)name; }
};

// Every backend's drawing size: throws UserError naming --size outside 1x1 .. 3840x2160.
void CheckCanvasSize(int width, int height);

// Decodes one UTF-8 code point at text[i], advancing i.
unsigned NextCodePoint(const std::string& text, size_t& i);

}  // namespace modescope
