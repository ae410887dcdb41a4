#include "app/editor_app.h"

#include <algorithm>
#include <chrono>
#include <cstdint>

#include <imgui_internal.h>  // ClosePopupsExceptModals

#include "rig/segment_distance.h"
#include "ui/keys.h"

namespace untangle::app {

StatusOr<std::unique_ptr<EditorApp>> EditorApp::create(const render::GlApi& gl, const std::string& state_dir) {
  std::unique_ptr<EditorApp> app(new EditorApp(gl, state_dir));
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // panel layout is fixed: no imgui.ini in the user's working directory
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 3.0f;
  auto scene = render::SceneRenderer::create(gl);
  if (!scene.is_ok()) return scene.status();
  app->scene_ = std::move(*scene);
  auto skin = render::SkinRenderer::create(gl);
  if (!skin.is_ok()) return skin.status();
  app->skin_ = std::move(*skin);
  auto overlay = render::OverlayRenderer::create(gl);
  if (!overlay.is_ok()) return overlay.status();
  app->overlay_ = std::move(*overlay);
  auto imgui = ImguiGlRenderer::create(gl);
  if (!imgui.is_ok()) return imgui.status();
  app->imgui_ = std::move(*imgui);
  for (auto& preview : app->previews_) {
    auto target = render::OffscreenTarget::create(gl, 112, 112);
    if (target.is_ok()) preview = std::move(*target);  // without one the slot shows no thumbnail
  }
  return app;
}

EditorApp::~EditorApp() {
  imgui_.reset();
  ImGui::DestroyContext();
}

Status EditorApp::open(const std::string& path) {
  Status s = editor_.open(path);
  if (!s.is_ok()) {
    editor_.messages().push_back(s.message());
    return s;
  }
  viewport_.camera.yaw = 25.0 * kDegToRad;
  viewport_.camera.pitch = 10.0 * kDegToRad;
  viewport_.frame(editor_, false);
  return s;
}

void EditorApp::upload_mesh() {
  // A new document (open, restore) brings a new mesh; the character's address tells them apart.
  const void* current = editor_.has_character() ? &editor_.character() : nullptr;
  if (current == uploaded_for_ && editor_.path() == uploaded_path_) return;
  uploaded_for_ = current;
  uploaded_path_ = editor_.path();
  if (!current) return;
  Status s = skin_->upload(editor_.character().skin, editor_.character().skeleton.joint_count());
  if (!s.is_ok()) editor_.messages().push_back(s.message());
  viewport_.floor_height = render::lowest_point(editor_.body(), editor_.bind_frames());
}

void EditorApp::frame(int fb_width, int fb_height, double dt) {
  const auto start = std::chrono::steady_clock::now();
  if (dt > 0.0) fps_ = fps_ == 0.0 ? 1.0 / dt : 0.95 * fps_ + 0.05 / dt;
  upload_mesh();
  update_previews();
  ImGui::NewFrame();
  // Escape closes an open menu or popup (ImGui leaves that to keyboard navigation, which is off:
  // the arrow keys turn joints). Modal dialogs answer Escape themselves.
  if (ImGui::IsKeyPressed(ui::keys::kEscape, false) && ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
    ImGui::ClosePopupsExceptModals();
  }
  panels_.draw(editor_, viewport_, fps_);
  const ImGuiIO& io = ImGui::GetIO();
  viewport_.handle_input(editor_, int(io.DisplaySize.x), int(io.DisplaySize.y));
  viewport_.draw_gizmo(editor_, int(io.DisplaySize.x), int(io.DisplaySize.y));
  viewport_.draw_hints(editor_);
  editor_.update(dt);
  ImGui::Render();
  upload_mesh();  // again: the panels may have opened another file
  draw_scene(fb_width, fb_height);
  imgui_->draw(ImGui::GetDrawData(), fb_width, fb_height);
  last_frame_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

rig::JointFrames EditorApp::draw_character(const VecX& q, const render::OrbitCamera& camera, int width, int height,
                                           const Vec3& color, double alpha, bool capsules_too) {
  // color zero: the default look (skin tone for the mesh, the style's colour for capsules).
  const bool mesh = viewport_.toggles.mesh && skin_->has_mesh();
  const Vec3 body_color = color != Vec3::Zero() ? color : mesh ? Vec3(0.80, 0.70, 0.62) : style_.capsule_color;
  rig::JointFrames frames;
  rig::forward_kinematics(editor_.character().skeleton, q, frames);
  if (mesh) {
    skin_->draw(render::skinning_matrices(editor_.bind_frames(), frames), camera, style_, width, height, body_color,
                alpha);
    if (capsules_too) {
      scene_->draw_capsules(editor_.body(), frames, camera, style_, width, height, style_.capsule_color, 0.5 * alpha);
    }
  } else {
    scene_->draw_capsules(editor_.body(), frames, camera, style_, width, height, body_color, alpha);
  }
  return frames;
}

void EditorApp::update_previews() {
  for (int s = 0; s < 2; ++s) {
    panels_.slot_preview[s] = nullptr;
    if (!previews_[s] || !editor_.has_character() || !editor_.has_slot(s)) continue;
    panels_.slot_preview[s] = reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(previews_[s]->texture()));
    const VecX& q = editor_.slot(s);
    if (preview_pose_[s].size() == q.size() && preview_pose_[s] == q) continue;
    preview_pose_[s] = q;
    rig::JointFrames frames;
    rig::forward_kinematics(editor_.character().skeleton, q, frames);
    const render::OrbitCamera camera = render::frame_body(editor_.body(), frames, viewport_.camera.yaw,
                                                          viewport_.camera.pitch);
    const int w = previews_[s]->width(), h = previews_[s]->height();
    previews_[s]->bind();
    render::SceneStyle style = style_;
    style.draw_floor = false;
    scene_->begin_frame(camera, style, w, h);
    draw_character(q, camera, w, h, Vec3::Zero(), 1.0, false);
    previews_[s]->unbind();
  }
}

void EditorApp::draw_scene(int width, int height) {
  style_.floor_height = viewport_.floor_height;
  const render::OrbitCamera& camera = viewport_.camera;
  scene_->begin_frame(camera, style_, width, height);
  if (!editor_.has_character()) return;
  const rig::Skeleton& skeleton = editor_.character().skeleton;
  const rig::Body& body = editor_.body();
  const VecX& shown = editor_.shown_pose();
  const Vec3 ghost_color(0.45, 0.65, 1.0);
  const rig::JointFrames frames = draw_character(shown, camera, width, height, Vec3::Zero(), 1.0,
                                                 viewport_.toggles.capsules);
  if (const VecX* ghost = editor_.ghost_pose()) draw_character(*ghost, camera, width, height, ghost_color, 0.35, false);

  render::Overlay overlay;
  if (viewport_.toggles.clearance) {
    // The closest pairs, red at contact fading to green at 10 cm: where the body is tangled.
    const std::vector<double> clearance = editor_.clearances_of(shown);
    std::vector<int> order(clearance.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
    const std::size_t shown_pairs = std::min<std::size_t>(order.size(), 8);
    std::partial_sort(order.begin(), order.begin() + shown_pairs, order.end(),
                      [&](int a, int b) { return clearance[a] < clearance[b]; });
    for (std::size_t i = 0; i < shown_pairs; ++i) {
      const rig::SegmentPair& p = body.pairs[order[i]];
      const rig::Segment &a = body.segments[p.a], &b = body.segments[p.b];
      const rig::ClosestPoints cp = rig::closest_points(rig::segment_start(frames, a), rig::segment_end(frames, a),
                                                        rig::segment_start(frames, b), rig::segment_end(frames, b));
      const double u = std::clamp(clearance[order[i]] / 0.10, 0.0, 1.0);
      const Vec4 color(1.0 - 0.8 * u, 0.2 + 0.7 * u, 0.2, 0.95);
      overlay.line(cp.on1, cp.on2, color, color);
      overlay.point(cp.on1, color);
      overlay.point(cp.on2, color);
    }
  }
  if (viewport_.toggles.joints) {
    for (int j = 1; j < skeleton.joint_count(); ++j) {
      const int parent = skeleton.joint(j).parent;
      overlay.line(frames.position[parent], frames.position[j], Vec4(0.95, 0.95, 0.95, 0.7), Vec4(0.95, 0.95, 0.95, 0.7));
    }
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      Vec4 color(0.9, 0.9, 0.95, 1.0);
      if (editor_.is_pinned(j)) color = Vec4(0.2, 0.85, 1.0, 1.0);
      if (j == editor_.selected()) color = Vec4(1.0, 0.6, 0.1, 1.0);
      overlay.point(frames.position[j], color);
    }
  }
  for (const rig::Pin& pin : editor_.pins()) {
    // The pin's anchor and how far the joint has drifted from it.
    overlay.point(pin.target, Vec4(0.2, 0.85, 1.0, 0.8));
    overlay.line(pin.target, frames.position[pin.joint], Vec4(0.2, 0.85, 1.0, 0.8), Vec4(0.2, 0.85, 1.0, 0.8));
  }
  overlay_->draw(overlay, camera, width, height);
}

}  // namespace untangle::app
