#pragma once
// Shader program building and GL error checks shared by every renderer on GlApi.
#include "core/status.h"
#include "render/gl_api.h"

namespace untangle::render {

// Compiles and links a vertex + fragment program; `what` names it in the error message.
StatusOr<GLuint> link_program(const GlApi& gl, const char* vert, const char* frag, const char* what);

// Ok, or a status naming the first pending GL error and `where` it was found.
Status check_gl(const GlApi& gl, const char* where);

}  // namespace untangle::render
