#include "renderer/pdf_canvas.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include "base/user_error.h"

namespace modescope {
namespace {

cairo_status_t AppendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

struct PdfCanvas::Impl {
  int width, height;
  std::string bytes;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;

  void Start() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
    bytes.clear();
    surface = cairo_pdf_surface_create_for_stream(AppendBytes, &bytes, width, height);
    cr = cairo_create(surface);
    cairo_select_font_face(cr, DefaultFontFamily().c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  }
  void Source(const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }
  void Path(const std::vector<Vec2>& pts) {
    cairo_new_path(cr);
    for (const Vec2& p : pts) cairo_line_to(cr, p.x(), p.y());
  }
  void StrokeWith(float w, const Color& c) {
    Source(c);
    cairo_set_line_width(cr, w);
    cairo_stroke(cr);
  }
};

PdfCanvas::PdfCanvas(int width, int height) {
  CheckCanvasSize(width, height);
  impl_ = std::make_unique<Impl>();
  impl_->width = width;
  impl_->height = height;
  impl_->Start();
}

PdfCanvas::~PdfCanvas() {
  if (impl_->cr) cairo_destroy(impl_->cr);
  if (impl_->surface) cairo_surface_destroy(impl_->surface);
}

int PdfCanvas::width() const { return impl_->width; }
int PdfCanvas::height() const { return impl_->height; }

void PdfCanvas::Clear(const Color& background) {
  impl_->Start();
  impl_->Source(background);
  cairo_paint(impl_->cr);
}

void PdfCanvas::FillRect(Vec2 a, Vec2 b, const Color& c) {
  cairo_new_path(impl_->cr);
  cairo_rectangle(impl_->cr, a.x(), a.y(), b.x() - a.x(), b.y() - a.y());
  impl_->Source(c);
  cairo_fill(impl_->cr);
}

void PdfCanvas::StrokeRect(Vec2 a, Vec2 b, float w, const Color& c) {
  cairo_new_path(impl_->cr);
  cairo_rectangle(impl_->cr, a.x(), a.y(), b.x() - a.x(), b.y() - a.y());
  impl_->StrokeWith(w, c);
}

void PdfCanvas::FillDisc(Vec2 center, float r, const Color& c) {
  cairo_new_path(impl_->cr);
  cairo_arc(impl_->cr, center.x(), center.y(), r, 0, 2 * M_PI);
  impl_->Source(c);
  cairo_fill(impl_->cr);
}

void PdfCanvas::StrokeDisc(Vec2 center, float r, float w, const Color& c) {
  cairo_new_path(impl_->cr);
  cairo_arc(impl_->cr, center.x(), center.y(), r, 0, 2 * M_PI);
  cairo_close_path(impl_->cr);
  impl_->StrokeWith(w, c);
}

void PdfCanvas::DrawPolyline(const std::vector<Vec2>& pts, float w, const Color& c) {
  if (pts.empty()) return;
  impl_->Path(pts);
  if (pts.size() == 1) cairo_line_to(impl_->cr, pts[0].x(), pts[0].y());  // a round dot
  cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_ROUND);
  impl_->StrokeWith(w, c);
}

void PdfCanvas::DrawDashedPolyline(const std::vector<Vec2>& pts, float w, float dash, float gap, const Color& c) {
  if (pts.empty()) return;
  const double pattern[] = {dash, gap};
  impl_->Path(pts);
  cairo_set_line_cap(impl_->cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_dash(impl_->cr, pattern, 2, 0);
  impl_->StrokeWith(w, c);
  cairo_set_dash(impl_->cr, nullptr, 0, 0);
}

void PdfCanvas::FillPolygon(const std::vector<Vec2>& pts, const Color& c) {
  if (pts.size() < 3) return;
  impl_->Path(pts);
  cairo_close_path(impl_->cr);
  impl_->Source(c);
  cairo_fill(impl_->cr);
}

void PdfCanvas::DrawImage(const Image& image, Vec2 tl, Vec2 size, float opacity) {
  if (image.width <= 0 || image.height <= 0) return;
  // Cairo's ARGB32 is premultiplied, native-endian 0xAARRGGBB.
  cairo_surface_t* img = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height);
  unsigned char* data = cairo_image_surface_get_data(img);
  const int stride = cairo_image_surface_get_stride(img);
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<uint32_t*>(data + y * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.Pixel(x, y);
      const uint32_t a = p[3];
      row[x] = (a << 24) | ((p[0] * a / 255) << 16) | ((p[1] * a / 255) << 8) | (p[2] * a / 255);
    }
  }
  cairo_surface_mark_dirty(img);
  cairo_t* cr = impl_->cr;
  cairo_save(cr);
  cairo_translate(cr, tl.x(), tl.y());
  cairo_scale(cr, size.x() / image.width, size.y() / image.height);
  cairo_set_source_surface(cr, img, 0, 0);
  cairo_paint_with_alpha(cr, opacity);
  cairo_restore(cr);
  cairo_surface_destroy(img);
}

void PdfCanvas::DrawText(const std::string& text, Vec2 origin, float size_px, const Color& c) {
  cairo_set_font_size(impl_->cr, size_px);
  cairo_move_to(impl_->cr, origin.x(), origin.y());
  impl_->Source(c);
  cairo_show_text(impl_->cr, text.c_str());
  cairo_new_path(impl_->cr);
}

float PdfCanvas::TextWidth(const std::string& text, float size_px) {
  cairo_set_font_size(impl_->cr, size_px);
  cairo_text_extents_t e;
  cairo_text_extents(impl_->cr, text.c_str(), &e);
  return static_cast<float>(e.x_advance);
}

std::string PdfCanvas::Finish() {
  cairo_show_page(impl_->cr);
  cairo_surface_finish(impl_->surface);
  if (cairo_surface_status(impl_->surface) != CAIRO_STATUS_SUCCESS) {
    throw UserError(std::string("pdf: ") + cairo_status_to_string(cairo_surface_status(impl_->surface)));
  }
  std::string out = std::move(impl_->bytes);
  impl_->Start();
  return out;
}

}  // namespace modescope
