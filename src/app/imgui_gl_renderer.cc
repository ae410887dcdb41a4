#include "app/imgui_gl_renderer.h"

#include <cstddef>
#include <cstdint>

#include "render/gl_program.h"
#include "render/shaders/imgui_frag.h"
#include "render/shaders/imgui_vert.h"

namespace untangle::app {

StatusOr<std::unique_ptr<ImguiGlRenderer>> ImguiGlRenderer::create(const render::GlApi& gl) {
  std::unique_ptr<ImguiGlRenderer> self(new ImguiGlRenderer(gl));
  StatusOr<GLuint> program = render::link_program(gl, render::shaders::kImguiVert, render::shaders::kImguiFrag, "imgui");
  if (!program.is_ok()) return program.status();
  self->program_ = *program;
  self->projection_location_ = gl.get_uniform_location(self->program_, "u_projection");
  self->texture_location_ = gl.get_uniform_location(self->program_, "u_texture");

  gl.gen_vertex_arrays(1, &self->vao_);
  gl.bind_vertex_array(self->vao_);
  gl.gen_buffers(1, &self->vbo_);
  gl.gen_buffers(1, &self->ibo_);
  gl.bind_buffer(GL_ARRAY_BUFFER, self->vbo_);
  gl.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, self->ibo_);
  const GLsizei stride = sizeof(ImDrawVert);
  gl.vertex_attrib_pointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(ImDrawVert, pos)));
  gl.vertex_attrib_pointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(ImDrawVert, uv)));
  gl.vertex_attrib_pointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride,
                           reinterpret_cast<const void*>(offsetof(ImDrawVert, col)));
  for (GLuint a = 0; a < 3; ++a) gl.enable_vertex_attrib_array(a);
  gl.bind_vertex_array(0);

  ImGuiIO& io = ImGui::GetIO();
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  gl.gen_textures(1, &self->font_texture_);
  gl.bind_texture(GL_TEXTURE_2D, self->font_texture_);
  gl.tex_parameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.tex_parameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.pixel_storei(GL_UNPACK_ALIGNMENT, 1);
  gl.tex_image_2d(GL_TEXTURE_2D, 0, GL_RGBA, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(self->font_texture_)));
  // Our draw call honours VtxOffset, so ImGui may emit meshes with more than 64k vertices.
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  io.BackendRendererName = "untangle_gl_api";
  Status ok = render::check_gl(gl, "ImguiGlRenderer setup");
  if (!ok.is_ok()) return ok;
  return self;
}

ImguiGlRenderer::~ImguiGlRenderer() {
  const GLuint buffers[] = {vbo_, ibo_};
  gl_.delete_buffers(2, buffers);
  gl_.delete_vertex_arrays(1, &vao_);
  gl_.delete_textures(1, &font_texture_);
  if (program_ != 0) gl_.delete_program(program_);
}

void ImguiGlRenderer::draw(const ImDrawData* data, int fb_width, int fb_height) {
  if (data == nullptr || fb_width <= 0 || fb_height <= 0) return;
  gl_.viewport(0, 0, fb_width, fb_height);
  gl_.enable(GL_BLEND);
  gl_.blend_equation(GL_FUNC_ADD);
  gl_.blend_func_separate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.disable(GL_CULL_FACE);
  gl_.disable(GL_DEPTH_TEST);
  gl_.enable(GL_SCISSOR_TEST);

  const float l = data->DisplayPos.x, r = data->DisplayPos.x + data->DisplaySize.x;
  const float t = data->DisplayPos.y, b = data->DisplayPos.y + data->DisplaySize.y;
  const float projection[16] = {2.0f / (r - l), 0, 0, 0, 0, 2.0f / (t - b), 0, 0, 0, 0, -1.0f, 0,
                                (r + l) / (l - r), (t + b) / (b - t), 0, 1.0f};
  gl_.use_program(program_);
  gl_.uniform_matrix4fv(projection_location_, 1, GL_FALSE, projection);
  gl_.uniform1i(texture_location_, 0);
  gl_.active_texture(GL_TEXTURE0);
  gl_.bind_vertex_array(vao_);
  const ImVec2 scale = data->FramebufferScale;
  for (int n = 0; n < data->CmdListsCount; ++n) {
    const ImDrawList* list = data->CmdLists[n];
    gl_.bind_buffer(GL_ARRAY_BUFFER, vbo_);
    gl_.buffer_data(GL_ARRAY_BUFFER, list->VtxBuffer.Size * sizeof(ImDrawVert), list->VtxBuffer.Data, GL_STREAM_DRAW);
    gl_.bind_buffer(GL_ELEMENT_ARRAY_BUFFER, ibo_);
    gl_.buffer_data(GL_ELEMENT_ARRAY_BUFFER, list->IdxBuffer.Size * sizeof(ImDrawIdx), list->IdxBuffer.Data,
                    GL_STREAM_DRAW);
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      if (cmd.UserCallback != nullptr) {
        if (cmd.UserCallback != ImDrawCallback_ResetRenderState) cmd.UserCallback(list, &cmd);
        continue;
      }
      const float x0 = (cmd.ClipRect.x - l) * scale.x, y0 = (cmd.ClipRect.y - t) * scale.y;
      const float x1 = (cmd.ClipRect.z - l) * scale.x, y1 = (cmd.ClipRect.w - t) * scale.y;
      if (x1 <= x0 || y1 <= y0) continue;
      // GL's scissor origin is the bottom-left corner.
      gl_.scissor(GLint(x0), GLint(fb_height - y1), GLsizei(x1 - x0), GLsizei(y1 - y0));
      gl_.bind_texture(GL_TEXTURE_2D, GLuint(reinterpret_cast<std::intptr_t>(cmd.TextureId)));
      gl_.draw_elements_base_vertex(GL_TRIANGLES, GLsizei(cmd.ElemCount),
                                    sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                                    reinterpret_cast<const void*>(cmd.IdxOffset * sizeof(ImDrawIdx)),
                                    GLint(cmd.VtxOffset));
    }
  }
  gl_.bind_vertex_array(0);
  gl_.use_program(0);
  gl_.disable(GL_SCISSOR_TEST);
  gl_.disable(GL_BLEND);
  gl_.enable(GL_DEPTH_TEST);
}

}  // namespace untangle::app
