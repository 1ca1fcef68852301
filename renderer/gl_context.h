#pragma once
// An off-screen OpenGL 3.3+ core context (OSMesa, llvmpipe) with a 4x
// multisample framebuffer; the one object that owns GL state. Drawing goes
// into the MSAA buffer; ReadPixels resolves (blits) and reads back top row first.
#include <memory>

#include "renderer/image.h"

namespace modescope {

class GlContext {
 public:
  static constexpr int kMaxWidth = 8192, kMaxHeight = 8192;  // pixels, after --scale;

  // Throws UserError naming the size when it is out of range or
  // when no context can be had.
  GlContext(int width, int height, int samples = 4);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

  // Binds the multisample framebuffer and makes the context current.
  void Bind();
  // Resolves the multisample buffer and reads it back as RGBA, row 0 at the top.
  Image ReadPixels();

 private:
  struct State;
  std::unique_ptr<State> s_;
  int width_, height_, samples_;
};

}  // namespace modescope
