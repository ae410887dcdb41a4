#include "render/gl_api.h"

#include <string>

namespace untangle::render {

Status load_gl_api(GetProcFn get_proc, GlApi& out) {
  if (get_proc == nullptr) return Status(StatusCode::kInternal, "No GL get-proc function was given.");
  std::string missing;
  // Converting void* to a function pointer is conditionally supported; every platform with GL
  // loaders (POSIX dlsym included) supports it, and reinterpret_cast states the intent.
#define UNTANGLE_GL_LOAD(member, type, name)                      \
  out.member = reinterpret_cast<type>(get_proc(name));            \
  if (out.member == nullptr) missing += std::string(missing.empty() ? "" : ", ") + name;
  UNTANGLE_GL_FUNCTIONS(UNTANGLE_GL_LOAD)
#undef UNTANGLE_GL_LOAD
  if (!missing.empty()) {
    return Status(StatusCode::kInternal,
                  "The GL context lacks entry points the renderer needs (" + missing +
                      "); it needs OpenGL 3.3 core.");
  }
  return Status::ok();
}

}  // namespace untangle::render
