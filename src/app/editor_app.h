#pragma once
// One frame of the editor, the same in the GLFW window and headless (OSMesa): ImGui panels,
// viewport input, the solver fetch, then the scene (skinned mesh, capsules, ghost, overlays) and
// the UI drawn on GlApi. The platform feeds ImGui's IO (display size, delta time, input) first.
#include <memory>
#include <string>

#include "app/imgui_gl_renderer.h"
#include "core/status.h"
#include "render/gl_api.h"
#include "render/offscreen_target.h"
#include "render/overlay_renderer.h"
#include "render/scene_renderer.h"
#include "render/skin_renderer.h"
#include "ui/editor.h"
#include "ui/panels.h"
#include "ui/viewport.h"

namespace untangle::app {

class EditorApp {
 public:
  // Creates the ImGui context (destroyed with the app) and the renderers; GL must be current.
  static StatusOr<std::unique_ptr<EditorApp>> create(const render::GlApi& gl, const std::string& state_dir);
  ~EditorApp();
  EditorApp(const EditorApp&) = delete;
  EditorApp& operator=(const EditorApp&) = delete;

  // Opens a file (keeping what was open on failure, with a message in the UI) and frames it.
  Status open(const std::string& path);
  // ImGui::NewFrame must not have been called; fb_* is the framebuffer in pixels.
  void frame(int fb_width, int fb_height, double dt);
  // The time the last frame took on this thread (UI + drawing), milliseconds.
  double last_frame_ms() const { return last_frame_ms_; }

  ui::Editor& editor() { return editor_; }
  ui::Viewport& viewport() { return viewport_; }
  ui::Panels& panels() { return panels_; }
  render::SceneStyle& style() { return style_; }

 private:
  EditorApp(const render::GlApi& gl, const std::string& state_dir) : gl_(gl), editor_(state_dir) {}
  void draw_scene(int width, int height);
  void upload_mesh();
  void update_previews();
  // The character at pose q (mesh, or capsules without one), returning its joint frames.
  rig::JointFrames draw_character(const VecX& q, const render::OrbitCamera& camera, int width, int height,
                                  const Vec3& color, double alpha, bool capsules_too);

  render::GlApi gl_;
  ui::Editor editor_;
  ui::Viewport viewport_;
  ui::Panels panels_;
  render::SceneStyle style_;
  std::unique_ptr<render::SceneRenderer> scene_;
  std::unique_ptr<render::SkinRenderer> skin_;
  std::unique_ptr<render::OverlayRenderer> overlay_;
  std::unique_ptr<ImguiGlRenderer> imgui_;
  std::unique_ptr<render::OffscreenTarget> previews_[2];  // the A/B slot thumbnails
  VecX preview_pose_[2];
  std::string uploaded_path_;
  const void* uploaded_for_ = nullptr;
  double last_frame_ms_ = 0.0, fps_ = 0.0;
};

}  // namespace untangle::app
