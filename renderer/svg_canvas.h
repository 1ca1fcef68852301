#pragma once
// The SVG backend of Canvas, text as <text> (editable, searchable), shapes as
// circles, polylines and polygons grouped by layer (<g class="agents">), images
// embedded as PNG. Written here rather than through Cairo because Cairo 1.16's
// SVG surface turns text into glyph outlines.
#include <memory>
#include <string>

#include "renderer/canvas.h"

namespace modescope {

class SvgCanvas : public Canvas {
 public:
  // Throws UserError for a bad size or an unreadable font (used for text widths).
  SvgCanvas(int width, int height, const std::string& font_path = DefaultFontPath());
  ~SvgCanvas() override;

  int width() const override;
  int height() const override;
  void Clear(const Color& background) override;
  void FillRect(Vec2 top_left, Vec2 bottom_right, const Color& c) override;
  void StrokeRect(Vec2 top_left, Vec2 bottom_right, float width_px, const Color& c) override;
  void FillDisc(Vec2 center, float radius_px, const Color& c) override;
  void StrokeDisc(Vec2 center, float radius_px, float width_px, const Color& c) override;
  void DrawPolyline(const std::vector<Vec2>& pts, float width_px, const Color& c) override;
  void DrawDashedPolyline(const std::vector<Vec2>& pts, float width_px, float dash_px, float gap_px,
                          const Color& c) override;
  void FillPolygon(const std::vector<Vec2>& convex, const Color& c) override;
  void DrawImage(const Image& image, Vec2 top_left, Vec2 size, float opacity) override;
  void DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c) override;
  float TextWidth(const std::string& text, float size_px) override;
  void BeginLayer(const std::string& name) override;

  // The whole document.
  std::string Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace modescope
