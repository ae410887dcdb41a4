#pragma once
// Our own GL 3.3 core loader: a table of exactly the entry points the renderer calls, filled per
// context from that context's get-proc function (OSMesaGetProcAddress, later glfwGetProcAddress).
// Nothing in the renderer calls a gl* symbol directly, so no libGL/libOpenGL is linked and the
// headless and windowed contexts can live in one binary (see ../shared/BUILD-NOTES.md).
//
// <GL/glcorearb.h> is used for the types, enum values and PFN typedefs only (no prototypes).
#include <GL/glcorearb.h>

#include "core/status.h"

namespace untangle::render {

// How a context hands out entry points; returns nullptr for an unknown name.
using GetProcFn = void* (*)(const char* name);

// X(member, PFN type, GL name): the single list the struct and the loader are both built from,
// so adding a call is one line.
#define UNTANGLE_GL_FUNCTIONS(X)                                                   \
  X(get_error, PFNGLGETERRORPROC, "glGetError")                                    \
  X(get_string, PFNGLGETSTRINGPROC, "glGetString")                                 \
  X(get_integerv, PFNGLGETINTEGERVPROC, "glGetIntegerv")                           \
  X(finish, PFNGLFINISHPROC, "glFinish")                                           \
  X(viewport, PFNGLVIEWPORTPROC, "glViewport")                                     \
  X(clear_color, PFNGLCLEARCOLORPROC, "glClearColor")                              \
  X(clear, PFNGLCLEARPROC, "glClear")                                              \
  X(enable, PFNGLENABLEPROC, "glEnable")                                           \
  X(disable, PFNGLDISABLEPROC, "glDisable")                                        \
  X(depth_func, PFNGLDEPTHFUNCPROC, "glDepthFunc")                                 \
  X(depth_mask, PFNGLDEPTHMASKPROC, "glDepthMask")                                 \
  X(blend_func, PFNGLBLENDFUNCPROC, "glBlendFunc")                                 \
  X(cull_face, PFNGLCULLFACEPROC, "glCullFace")                                    \
  X(create_shader, PFNGLCREATESHADERPROC, "glCreateShader")                        \
  X(shader_source, PFNGLSHADERSOURCEPROC, "glShaderSource")                        \
  X(compile_shader, PFNGLCOMPILESHADERPROC, "glCompileShader")                     \
  X(get_shaderiv, PFNGLGETSHADERIVPROC, "glGetShaderiv")                           \
  X(get_shader_info_log, PFNGLGETSHADERINFOLOGPROC, "glGetShaderInfoLog")          \
  X(delete_shader, PFNGLDELETESHADERPROC, "glDeleteShader")                        \
  X(create_program, PFNGLCREATEPROGRAMPROC, "glCreateProgram")                     \
  X(attach_shader, PFNGLATTACHSHADERPROC, "glAttachShader")                        \
  X(link_program, PFNGLLINKPROGRAMPROC, "glLinkProgram")                           \
  X(get_programiv, PFNGLGETPROGRAMIVPROC, "glGetProgramiv")                        \
  X(get_program_info_log, PFNGLGETPROGRAMINFOLOGPROC, "glGetProgramInfoLog")       \
  X(delete_program, PFNGLDELETEPROGRAMPROC, "glDeleteProgram")                     \
  X(use_program, PFNGLUSEPROGRAMPROC, "glUseProgram")                              \
  X(get_uniform_location, PFNGLGETUNIFORMLOCATIONPROC, "glGetUniformLocation")     \
  X(uniform1f, PFNGLUNIFORM1FPROC, "glUniform1f")                                  \
  X(uniform3fv, PFNGLUNIFORM3FVPROC, "glUniform3fv")                               \
  X(uniform4fv, PFNGLUNIFORM4FVPROC, "glUniform4fv")                               \
  X(uniform_matrix4fv, PFNGLUNIFORMMATRIX4FVPROC, "glUniformMatrix4fv")            \
  X(gen_vertex_arrays, PFNGLGENVERTEXARRAYSPROC, "glGenVertexArrays")              \
  X(bind_vertex_array, PFNGLBINDVERTEXARRAYPROC, "glBindVertexArray")              \
  X(delete_vertex_arrays, PFNGLDELETEVERTEXARRAYSPROC, "glDeleteVertexArrays")     \
  X(gen_buffers, PFNGLGENBUFFERSPROC, "glGenBuffers")                              \
  X(bind_buffer, PFNGLBINDBUFFERPROC, "glBindBuffer")                              \
  X(buffer_data, PFNGLBUFFERDATAPROC, "glBufferData")                              \
  X(delete_buffers, PFNGLDELETEBUFFERSPROC, "glDeleteBuffers")                     \
  X(vertex_attrib_pointer, PFNGLVERTEXATTRIBPOINTERPROC, "glVertexAttribPointer")  \
  X(enable_vertex_attrib_array, PFNGLENABLEVERTEXATTRIBARRAYPROC, "glEnableVertexAttribArray") \
  X(draw_arrays, PFNGLDRAWARRAYSPROC, "glDrawArrays")                              \
  X(draw_elements, PFNGLDRAWELEMENTSPROC, "glDrawElements")                        \
  X(draw_elements_base_vertex, PFNGLDRAWELEMENTSBASEVERTEXPROC, "glDrawElementsBaseVertex") \
  X(scissor, PFNGLSCISSORPROC, "glScissor")                                        \
  X(blend_equation, PFNGLBLENDEQUATIONPROC, "glBlendEquation")                     \
  X(blend_func_separate, PFNGLBLENDFUNCSEPARATEPROC, "glBlendFuncSeparate")        \
  X(active_texture, PFNGLACTIVETEXTUREPROC, "glActiveTexture")                     \
  X(gen_textures, PFNGLGENTEXTURESPROC, "glGenTextures")                           \
  X(bind_texture, PFNGLBINDTEXTUREPROC, "glBindTexture")                           \
  X(delete_textures, PFNGLDELETETEXTURESPROC, "glDeleteTextures")                  \
  X(tex_image_2d, PFNGLTEXIMAGE2DPROC, "glTexImage2D")                             \
  X(tex_parameteri, PFNGLTEXPARAMETERIPROC, "glTexParameteri")                     \
  X(pixel_storei, PFNGLPIXELSTOREIPROC, "glPixelStorei")                           \
  X(read_pixels, PFNGLREADPIXELSPROC, "glReadPixels")                              \
  X(uniform1i, PFNGLUNIFORM1IPROC, "glUniform1i")                                 \
  X(gen_framebuffers, PFNGLGENFRAMEBUFFERSPROC, "glGenFramebuffers")               \
  X(bind_framebuffer, PFNGLBINDFRAMEBUFFERPROC, "glBindFramebuffer")               \
  X(delete_framebuffers, PFNGLDELETEFRAMEBUFFERSPROC, "glDeleteFramebuffers")      \
  X(framebuffer_texture_2d, PFNGLFRAMEBUFFERTEXTURE2DPROC, "glFramebufferTexture2D") \
  X(check_framebuffer_status, PFNGLCHECKFRAMEBUFFERSTATUSPROC, "glCheckFramebufferStatus") \
  X(gen_renderbuffers, PFNGLGENRENDERBUFFERSPROC, "glGenRenderbuffers")            \
  X(bind_renderbuffer, PFNGLBINDRENDERBUFFERPROC, "glBindRenderbuffer")            \
  X(delete_renderbuffers, PFNGLDELETERENDERBUFFERSPROC, "glDeleteRenderbuffers")   \
  X(renderbuffer_storage, PFNGLRENDERBUFFERSTORAGEPROC, "glRenderbufferStorage")   \
  X(framebuffer_renderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC, "glFramebufferRenderbuffer")

struct GlApi {
#define UNTANGLE_GL_MEMBER(member, type, name) type member = nullptr;
  UNTANGLE_GL_FUNCTIONS(UNTANGLE_GL_MEMBER)
#undef UNTANGLE_GL_MEMBER
};

// Fills `out` from get_proc (the context must be current: some drivers only resolve then).
// Fails, naming every missing entry point, when the context lacks any of them.
Status load_gl_api(GetProcFn get_proc, GlApi& out);

}  // namespace untangle::render
