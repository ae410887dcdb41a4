// This file alone sees <GL/osmesa.h> (which pulls in <GL/gl.h>): keeping it apart from
// <GL/glcorearb.h> users avoids the two headers' clashing declarations.
#include "render/osmesa_context.h"

#include <GL/osmesa.h>

#include <string>

namespace untangle::render {

struct OsmesaContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // RGBA8, the colour buffer OSMesa renders into
  void (*finish)() = nullptr;
};

StatusOr<std::unique_ptr<OsmesaContext>> OsmesaContext::create(int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384) {
    return invalid_input("The image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " is not between 1x1 and 16384x16384.");
  }
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                         OSMESA_DEPTH_BITS, 24,
                         OSMESA_STENCIL_BITS, 0,
                         OSMESA_ACCUM_BITS, 0,
                         OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3,
                         OSMESA_CONTEXT_MINOR_VERSION, 3,
                         0};
  std::unique_ptr<OsmesaContext> self(new OsmesaContext());
  self->impl_ = std::make_unique<Impl>();
  self->impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (self->impl_->context == nullptr) {
    return Status(StatusCode::kInternal,
                  "OSMesa could not create an OpenGL 3.3 core context (is libosmesa6 with llvmpipe installed?).");
  }
  self->width_ = width;
  self->height_ = height;
  self->impl_->buffer.assign(static_cast<std::size_t>(width) * height * 4, 0);
  Status current = self->make_current();
  if (!current.is_ok()) return current;
  self->impl_->finish = reinterpret_cast<void (*)()>(OSMesaGetProcAddress("glFinish"));
  return self;
}

OsmesaContext::~OsmesaContext() {
  if (impl_ && impl_->context != nullptr) OSMesaDestroyContext(impl_->context);
}

Status OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    return Status(StatusCode::kInternal, "OSMesa could not make its context current.");
  }
  // OSMesa stores the bottom row first by default; top-down is what image files and every
  // caller want, and asking OSMesa for it saves a flip per frame. Set after MakeCurrent: it
  // applies to the current context.
  OSMesaPixelStore(OSMESA_Y_UP, 0);
  return Status::ok();
}

void* OsmesaContext::get_proc(const char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(name));
}

std::vector<std::uint8_t> OsmesaContext::read_rgba() {
  if (impl_->finish != nullptr) impl_->finish();
  return impl_->buffer;
}

}  // namespace untangle::render
