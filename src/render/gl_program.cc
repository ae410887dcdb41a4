#include "render/gl_program.h"

#include <cstdio>
#include <string>

namespace untangle::render {
namespace {

StatusOr<GLuint> compile(const GlApi& gl, GLenum kind, const char* source, const char* what) {
  GLuint shader = gl.create_shader(kind);
  gl.shader_source(shader, 1, &source, nullptr);
  gl.compile_shader(shader);
  GLint ok = GL_FALSE;
  gl.get_shaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {0};
    gl.get_shader_info_log(shader, sizeof(log), nullptr, log);
    gl.delete_shader(shader);
    return Status(StatusCode::kInternal, std::string("Shader ") + what + " did not compile: " + log);
  }
  return shader;
}

}  // namespace

StatusOr<GLuint> link_program(const GlApi& gl, const char* vert, const char* frag, const char* what) {
  StatusOr<GLuint> vs = compile(gl, GL_VERTEX_SHADER, vert, what);
  if (!vs.is_ok()) return vs.status();
  StatusOr<GLuint> fs = compile(gl, GL_FRAGMENT_SHADER, frag, what);
  if (!fs.is_ok()) {
    gl.delete_shader(*vs);
    return fs.status();
  }
  GLuint program = gl.create_program();
  gl.attach_shader(program, *vs);
  gl.attach_shader(program, *fs);
  gl.link_program(program);
  // The program keeps the compiled stages; flagging them now frees them with the program.
  gl.delete_shader(*vs);
  gl.delete_shader(*fs);
  GLint ok = GL_FALSE;
  gl.get_programiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    char log[2048] = {0};
    gl.get_program_info_log(program, sizeof(log), nullptr, log);
    gl.delete_program(program);
    return Status(StatusCode::kInternal, std::string("Shader program ") + what + " did not link: " + log);
  }
  return program;
}

Status check_gl(const GlApi& gl, const char* where) {
  const GLenum error = gl.get_error();
  if (error == GL_NO_ERROR) return Status::ok();
  char message[96];
  std::snprintf(message, sizeof(message), "GL error 0x%04X in %s.", static_cast<unsigned>(error), where);
  return Status(StatusCode::kInternal, message);
}

void begin_translucent(const GlApi& gl, double alpha) {
  if (alpha >= 1.0) return;
  gl.enable(GL_BLEND);
  gl.blend_func(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.depth_mask(GL_FALSE);
}

void end_translucent(const GlApi& gl) {
  gl.disable(GL_BLEND);
  gl.depth_mask(GL_TRUE);
}

}  // namespace untangle::render
