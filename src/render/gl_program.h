#pragma once
// Shader program building and GL error checks shared by every renderer on GlApi.
#include "core/status.h"
#include "render/gl_api.h"

namespace untangle::render {

// Compiles and links a vertex + fragment program; `what` names it in the error message.
StatusOr<GLuint> link_program(const GlApi& gl, const char* vert, const char* frag, const char* what);

// Ok, or a status naming the first pending GL error and `where` it was found.
Status check_gl(const GlApi& gl, const char* where);

// Ghosts (alpha < 1) blend over what is drawn without hiding what lies behind them; opaque draws
// change nothing. end_translucent restores the opaque state every renderer starts from.
void begin_translucent(const GlApi& gl, double alpha);
void end_translucent(const GlApi& gl);

}  // namespace untangle::render
