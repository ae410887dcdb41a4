#include "render/offscreen_target.h"

#include "render/gl_program.h"

namespace untangle::render {

StatusOr<std::unique_ptr<OffscreenTarget>> OffscreenTarget::create(const GlApi& gl, int width, int height) {
  std::unique_ptr<OffscreenTarget> self(new OffscreenTarget(gl));
  self->width_ = width;
  self->height_ = height;
  gl.gen_textures(1, &self->texture_);
  gl.bind_texture(GL_TEXTURE_2D, self->texture_);
  gl.tex_parameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.tex_parameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  gl.gen_renderbuffers(1, &self->depth_);
  gl.bind_renderbuffer(GL_RENDERBUFFER, self->depth_);
  gl.renderbuffer_storage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width, height);
  gl.gen_framebuffers(1, &self->framebuffer_);
  gl.bind_framebuffer(GL_FRAMEBUFFER, self->framebuffer_);
  gl.framebuffer_texture_2d(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, self->texture_, 0);
  gl.framebuffer_renderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, self->depth_);
  const GLenum status = gl.check_framebuffer_status(GL_FRAMEBUFFER);
  gl.bind_framebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) return Status(StatusCode::kInternal, "The preview framebuffer is incomplete.");
  Status ok = check_gl(gl, "OffscreenTarget::create");
  if (!ok.is_ok()) return ok;
  return self;
}

OffscreenTarget::~OffscreenTarget() {
  gl_.delete_framebuffers(1, &framebuffer_);
  gl_.delete_renderbuffers(1, &depth_);
  gl_.delete_textures(1, &texture_);
}

void OffscreenTarget::bind() { gl_.bind_framebuffer(GL_FRAMEBUFFER, framebuffer_); }
void OffscreenTarget::unbind() { gl_.bind_framebuffer(GL_FRAMEBUFFER, 0); }

}  // namespace untangle::render
