#include "renderer/gl_context.h"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <cstring>
#include <string>
#include <vector>
#include "base/user_error.h"

namespace modescope {

struct GlContext::State {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> backing;  // OSMesa's default framebuffer (unused for drawing)
  GLuint msaa_fbo = 0, msaa_color = 0, resolve_fbo = 0, resolve_color = 0;
};

GlContext::GlContext(int width, int height, int samples)
    : s_(std::make_unique<State>()), width_(width), height_(height), samples_(samples) {
  if (width < 1 || height < 1 || width > kMaxWidth || height > kMaxHeight) {
    throw UserError("--size/--scale: " + std::to_string(width) + "x" + std::to_string(height) +
                             " pixels is outside 1x1 .. " + std::to_string(kMaxWidth) + "x" + std::to_string(kMaxHeight));
  }
  const int attribs[] = {OSMESA_FORMAT,      OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,  OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  s_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!s_->ctx) throw UserError("renderer: cannot create an OSMesa OpenGL 3.3 core context");
  // The default framebuffer is never drawn to; a 1x1 backing store makes the context current.
  s_->backing.resize(4);
  if (!OSMesaMakeCurrent(s_->ctx, s_->backing.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    OSMesaDestroyContext(s_->ctx);
    throw UserError("renderer: cannot make the OSMesa context current");
  }
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::min(samples, static_cast<int>(max_samples));
  glGenRenderbuffers(1, &s_->msaa_color);
  glBindRenderbuffer(GL_RENDERBUFFER, s_->msaa_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
  glGenFramebuffers(1, &s_->msaa_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, s_->msaa_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s_->msaa_color);
  const bool msaa_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glGenRenderbuffers(1, &s_->resolve_color);
  glBindRenderbuffer(GL_RENDERBUFFER, s_->resolve_color);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &s_->resolve_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, s_->resolve_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s_->resolve_color);
  const bool resolve_ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  if (!msaa_ok || !resolve_ok) {
    OSMesaDestroyContext(s_->ctx);
    throw UserError("renderer: cannot allocate a " + std::to_string(width) + "x" + std::to_string(height) +
                             " multisample framebuffer");
  }
  Bind();
}

GlContext::~GlContext() {
  if (!s_->ctx) return;
  OSMesaMakeCurrent(s_->ctx, s_->backing.data(), GL_UNSIGNED_BYTE, 1, 1);
  glDeleteFramebuffers(1, &s_->msaa_fbo);
  glDeleteFramebuffers(1, &s_->resolve_fbo);
  glDeleteRenderbuffers(1, &s_->msaa_color);
  glDeleteRenderbuffers(1, &s_->resolve_color);
  OSMesaDestroyContext(s_->ctx);
}

void GlContext::Bind() {
  OSMesaMakeCurrent(s_->ctx, s_->backing.data(), GL_UNSIGNED_BYTE, 1, 1);
  glBindFramebuffer(GL_FRAMEBUFFER, s_->msaa_fbo);
  glViewport(0, 0, width_, height_);
}

Image GlContext::ReadPixels() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s_->msaa_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s_->resolve_fbo);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, s_->resolve_fbo);
  Image img(width_, height_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  // GL's row 0 is the bottom; images have row 0 at the top.
  const size_t row = static_cast<size_t>(width_) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < height_ / 2; ++y) {
    std::uint8_t* a = img.rgba.data() + y * row;
    std::uint8_t* b = img.rgba.data() + (height_ - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  Bind();
  return img;
}

}  // namespace modescope
