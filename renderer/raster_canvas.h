#pragma once
// The raster backend of Canvas: an off-screen GL context (OSMesa) with 4x MSAA
// triangles for shapes, FreeType text and textured quads for images. Commands
// are batched in order and drawn by Finish(). `scale` > 1 renders the same
// drawing at print resolution (a 1280x720 view at scale 2 is 2560x1440 pixels).
#include <memory>
#include <string>

#include "renderer/canvas.h"

namespace modescope {

class RasterCanvas : public Canvas {
 public:
  // Throws UserError for a bad size or scale, no GL context or an unreadable font.
  RasterCanvas(int width, int height, float scale = 1.0f, const std::string& font_path = DefaultFontPath());
  ~RasterCanvas() override;

  int width() const override;
  int height() const override;
  float scale() const;
  void Clear(const Color& background) override;
  void FillRect(Vec2 top_left, Vec2 bottom_right, const Color& c) override;
  void FillDisc(Vec2 center, float radius_px, const Color& c) override;
  void StrokeDisc(Vec2 center, float radius_px, float width_px, const Color& c) override;
  void DrawPolyline(const std::vector<Vec2>& pts, float width_px, const Color& c) override;
  void DrawDashedPolyline(const std::vector<Vec2>& pts, float width_px, float dash_px, float gap_px,
                          const Color& c) override;
  void FillPolygon(const std::vector<Vec2>& convex, const Color& c) override;
  void DrawImage(const Image& image, Vec2 top_left, Vec2 size, float opacity) override;
  void DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c) override;
  float TextWidth(const std::string& text, float size_px) override;

  // Draws every command and reads the frame back (width*scale x height*scale pixels).
  Image Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace modescope
