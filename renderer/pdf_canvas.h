#pragma once
// The PDF backend of Canvas through Cairo: one page of width x height points
// (a view's pixel is a point), text as text in the embedded font, images embedded.
#include <memory>
#include <string>

#include "renderer/canvas.h"

namespace modescope {

class PdfCanvas : public Canvas {
 public:
  // Throws UserError for a bad size.
  PdfCanvas(int width, int height);
  ~PdfCanvas() override;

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

  // Ends the page and returns the whole document.
  std::string Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace modescope
