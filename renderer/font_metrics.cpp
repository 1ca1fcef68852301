#include "renderer/font_metrics.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <map>

#include "base/user_error.h"
#include "renderer/canvas.h"

namespace modescope {

struct FontMetrics::Impl {
  FT_Library ft = nullptr;
  FT_Face face = nullptr;
  std::map<unsigned, float> advance_per_em;  // code point -> advance in ems
};

FontMetrics::FontMetrics(const std::string& font_path) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->ft)) throw UserError("renderer: cannot initialise FreeType");
  if (FT_New_Face(impl_->ft, font_path.c_str(), 0, &impl_->face)) {
    FT_Done_FreeType(impl_->ft);
    throw UserError(font_path + ": cannot load font");
  }
}

FontMetrics::~FontMetrics() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->ft);
}

float FontMetrics::TextWidth(const std::string& text, float size_px) {
  float ems = 0;
  for (size_t i = 0; i < text.size();) {
    const unsigned cp = NextCodePoint(text, i);
    auto it = impl_->advance_per_em.find(cp);
    if (it == impl_->advance_per_em.end()) {
      // Unscaled design units: the advance is exact and independent of size.
      float a = 0;
      if (FT_Load_Char(impl_->face, cp, FT_LOAD_NO_SCALE) == 0) {
        a = static_cast<float>(impl_->face->glyph->advance.x) / impl_->face->units_per_EM;
      }
      it = impl_->advance_per_em.emplace(cp, a).first;
    }
    ems += it->second;
  }
  return ems * size_px;
}

}  // namespace modescope
