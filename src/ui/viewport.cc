#include "ui/viewport.h"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "rig/forward_kinematics.h"
#include "ui/keys.h"
#include "ui/picking.h"

namespace untangle::ui {

void Viewport::frame(const Editor& editor, bool selected_only) {
  if (!editor.has_character()) return;
  rig::JointFrames frames;
  rig::forward_kinematics(editor.character().skeleton, editor.shown_pose(), frames);
  const render::OrbitCamera framed = render::frame_body(editor.body(), frames, camera.yaw, camera.pitch);
  if (selected_only && editor.selected() >= 0) {
    camera.target = frames.position[editor.selected()];
    camera.distance = 0.4 * framed.distance;
  } else {
    camera = framed;
    // The panels cover the right and bottom of the window: step back so the body stays clear of them.
    camera.distance *= 1.25;
  }
  floor_height = render::lowest_point(editor.body(), rig::JointFrames(editor.bind_frames()));
}

bool Viewport::place_gizmo(const Editor& editor, int width, int height) {
  const int j = editor.selected();
  if (!toggles.gizmo || !editor.has_character() || j <= 0 || editor.view() != View::kEdit) return false;
  const rig::Skeleton& skeleton = editor.character().skeleton;
  if (j >= skeleton.joint_count()) return false;
  rig::JointFrames frames;
  rig::forward_kinematics(skeleton, editor.pose(), frames);
  const std::array<bool, 3> enabled = {skeleton.is_free(3 * j), skeleton.is_free(3 * j + 1),
                                       skeleton.is_free(3 * j + 2)};
  if (!enabled[0] && !enabled[1] && !enabled[2]) return false;
  gizmo_.place(frames.position[j], frames.axes[j], camera, width, height, enabled);
  return true;
}

void Viewport::draw_gizmo(const Editor& editor, int width, int height) {
  if (!place_gizmo(editor, width, height)) return;
  ImDrawList* draw = ImGui::GetBackgroundDrawList();
  // x, y, z as in Blender: red, green, blue.
  const ImVec4 base[3] = {ImVec4(0.93f, 0.27f, 0.27f, 1.0f), ImVec4(0.47f, 0.82f, 0.24f, 1.0f),
                          ImVec4(0.27f, 0.52f, 0.98f, 1.0f)};
  const int active = turning_ >= 0 ? turning_ : hovered_ring_;
  auto pixel = [&](const Vec3& p) {
    const Eigen::Vector2d px = gizmo_.to_pixel(p);
    return ImVec2(float(px.x()), float(px.y()));
  };
  // Pass 0: the halves behind the joint, dim and thin; pass 1: the front halves over a dark
  // outline that keeps them legible on the skin and the floor. The highlighted ring goes last.
  int order[3] = {0, 1, 2};
  if (active >= 0) std::swap(order[active], order[2]);
  for (int pass = 0; pass < 2; ++pass) {
    for (int a : order) {
      if (!gizmo_.enabled(a)) continue;
      const bool lit = a == active;
      ImVec4 c = base[a];
      if (lit) c = ImVec4(0.55f * c.x + 0.45f, 0.55f * c.y + 0.45f, 0.55f * c.z + 0.45f, 1.0f);
      const std::vector<Vec3> points = gizmo_.ring_points(a, 96);
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec3& p = points[i];
        const Vec3& q = points[(i + 1) % points.size()];
        const bool front = gizmo_.faces_camera(0.5 * (p + q));
        if (front != (pass == 1)) continue;
        if (front) {
          draw->AddLine(pixel(p), pixel(q), IM_COL32(0, 0, 0, 110), lit ? 6.0f : 4.5f);
          draw->AddLine(pixel(p), pixel(q), ImGui::ColorConvertFloat4ToU32(c), lit ? 3.5f : 2.2f);
        } else {
          c.w = lit ? 0.6f : 0.32f;
          draw->AddLine(pixel(p), pixel(q), ImGui::ColorConvertFloat4ToU32(c), lit ? 2.0f : 1.3f);
        }
      }
    }
  }
  if (turning_ >= 0) {
    // The spoke to where the drag holds the ring, and the coordinate's value.
    const ImVec2 center = pixel(gizmo_.center()), grab = pixel(gizmo_.grab_point());
    draw->AddLine(center, grab, IM_COL32(255, 255, 255, 200), 1.5f);
    draw->AddCircleFilled(grab, 4.0f, IM_COL32(255, 255, 255, 230));
    const int k = 3 * editor.selected() + turning_;
    const rig::Skeleton& skeleton = editor.character().skeleton;
    char text[96];
    const char* names = "xyz";
    if (std::isfinite(skeleton.lower(k)) && std::isfinite(skeleton.upper(k))) {
      std::snprintf(text, sizeof(text), "%c %.1f deg  [%.0f, %.0f]%s", names[turning_], editor.pose()[k] * kRadToDeg,
                    skeleton.lower(k) * kRadToDeg, skeleton.upper(k) * kRadToDeg, blocked_ ? "  blocked" : "");
    } else {
      std::snprintf(text, sizeof(text), "%c %.1f deg%s", names[turning_], editor.pose()[k] * kRadToDeg,
                    blocked_ ? "  blocked" : "");
    }
    const float r = float(RotateGizmo::kRadiusPixels);
    const ImVec2 at(center.x + 0.75f * r, center.y - r - 18.0f);
    draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + ImGui::CalcTextSize(text).x + 4, at.y + 16),
                        IM_COL32(20, 22, 28, 190), 3.0f);
    draw->AddText(at, IM_COL32(255, 255, 255, 255), text);
  }
}

void Viewport::change_chain(const Editor& editor, int bones) {
  const rig::Skeleton& skeleton = editor.character().skeleton;
  const int longest = int(runtime::drag_chain(skeleton, editor.selected(), 0).size());
  chain_bones_ = std::clamp(chain_bones_ + bones, 1, std::max(longest, 1));
}

void Viewport::continue_drag(Editor& editor, int width, int height) {
  ImGuiIO& io = ImGui::GetIO();
  const Eigen::Vector2d mouse(io.MousePos.x, io.MousePos.y);
  if (!io.MouseDown[0]) {
    editor.end_drag();
    blocked_ = false;
    chain_bones_ = 0;
    return;
  }
  // Like Blender's auto-IK: the wheel or PageUp/PageDown while the button is held.
  int bones = io.MouseWheel > 0.0f ? 1 : io.MouseWheel < 0.0f ? -1 : 0;
  if (ImGui::IsKeyPressed(keys::kPageUp, true)) ++bones;
  if (ImGui::IsKeyPressed(keys::kPageDown, true)) --bones;
  if (bones != 0) change_chain(editor, bones);
  drag_moved_ = drag_moved_ || (mouse - press_at_).norm() >= kDragThreshold;
  if (drag_moved_ && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    drag_point_ = view_plane_point(camera_ray(camera, width, height, mouse), camera, drag_point_);
  }
  // Every frame once the drag has begun, not only on motion: a blocked limb keeps sliding
  // toward the cursor.
  if (drag_moved_) blocked_ = editor.drag_to(drag_point_, io.KeyCtrl, chain_bones_).blocked;
}

void Viewport::handle_input(Editor& editor, int width, int height) {
  ImGuiIO& io = ImGui::GetIO();
  if (width <= 0 || height <= 0) return;
  const bool mouse_free = !io.WantCaptureMouse || editor.dragging();
  const Eigen::Vector2d mouse(io.MousePos.x, io.MousePos.y);
  const double dx = io.MouseDelta.x, dy = io.MouseDelta.y;
  const bool mouse_valid = io.MousePos.x > -1e30f;
  const bool joint_drag = editor.dragging() && chain_bones_ > 0;

  // --- camera ---
  if (mouse_free && mouse_valid) {
    const bool alt_orbit = io.KeyAlt && io.MouseDown[0] && !editor.dragging();
    if (io.MouseDown[2] || alt_orbit) {
      if (io.KeyShift) {
        // Pan in the view plane, by the distance a pixel covers at the target.
        const double pixel = 2.0 * camera.distance * std::tan(0.5 * camera.fov_y) / height;
        const Vec3 forward = (camera.target - camera.eye()).normalized();
        const Vec3 right = forward.cross(Vec3::UnitY()).normalized();
        const Vec3 up = right.cross(forward);
        camera.target += pixel * (-dx * right + dy * up);
      } else {
        camera.yaw -= dx * 0.008;
        camera.pitch = std::clamp(camera.pitch + dy * 0.008, -89.0 * kDegToRad, 89.0 * kDegToRad);
      }
    }
    // While a joint is dragged the wheel sets the IK chain instead.
    if (io.MouseWheel != 0.0f && !joint_drag) camera.distance *= std::pow(0.88, io.MouseWheel);
  }

  // --- modal G / R: it owns the pointer and the keys until confirmed or cancelled ---
  if (modal_.active()) {
    modal_.update(editor, camera, width, height);
    return;
  }

  // --- selection and dragging ---
  if (editor.has_character() && mouse_valid) {
    const bool gizmo_shown = place_gizmo(editor, width, height);
    if (!editor.dragging()) hovered_ring_ = gizmo_shown && mouse_free ? gizmo_.pick(mouse) : -1;
    // The selected joint's own dot wins over the rings drawn around it: it can still be dragged.
    if (!editor.dragging() && gizmo_shown && (gizmo_.to_pixel(gizmo_.center()) - mouse).norm() <= kDotPickPixels)
      hovered_ring_ = -1;
    if (mouse_free && io.MouseClicked[0] && !io.KeyAlt && hovered_ring_ >= 0) {
      // A ring of the gizmo: turn that coordinate of the selected joint.
      turning_ = hovered_ring_;
      gizmo_.begin(turning_, mouse);
      turn_target_ = editor.pose()[3 * editor.selected() + turning_];
      editor.begin_drag();
    } else if (mouse_free && io.MouseClicked[0] && !io.KeyAlt) {
      rig::JointFrames frames;
      rig::forward_kinematics(editor.character().skeleton, editor.shown_pose(), frames);
      const Ray ray = camera_ray(camera, width, height, mouse);
      const int joint = pick_joint(ray, editor.body(), frames, 0.012 * camera.distance);
      editor.select(joint);
      if (joint > 0) {
        if (editor.view() != View::kEdit) editor.adopt_shown_pose();
        editor.begin_drag();
        drag_point_ = frames.position[joint];
        press_at_ = mouse;
        drag_moved_ = false;
        // The limb by default (hand -> shoulder), as many bones as that.
        chain_bones_ = std::max<int>(
            1, int(runtime::drag_chain(editor.character().skeleton, joint, runtime::DragOptions::kLimbChain).size()));
      }
    }
    if (editor.dragging() && turning_ >= 0) {
      if (io.MouseDown[0]) {
        const int k = 3 * editor.selected() + turning_;
        const rig::Skeleton& skeleton = editor.character().skeleton;
        if (dx != 0.0 || dy != 0.0) {
          turn_target_ = std::clamp(turn_target_ + gizmo_.drag(mouse), skeleton.lower(k), skeleton.upper(k));
        }
        // Every frame: a turn stopped by another limb keeps pressing toward the cursor's angle.
        blocked_ = editor.turn_selected(turning_, turn_target_ - editor.pose()[k], io.KeyCtrl).blocked;
      } else {
        editor.end_drag();
        gizmo_.end();
        turning_ = -1;
        blocked_ = false;
      }
    } else if (editor.dragging()) {
      continue_drag(editor, width, height);
    }
  }
  handle_keys(editor);
}

void Viewport::handle_keys(Editor& editor) {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureKeyboard) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  auto repeat = [](int key) { return ImGui::IsKeyPressed(key, true); };
  if (io.KeyCtrl && pressed(keys::kZ)) io.KeyShift ? editor.redo() : editor.undo();
  if (io.KeyCtrl && pressed(keys::kY)) editor.redo();
  // Blender's numpad: 1 front, 3 right, 7 top; with Ctrl the opposite (back, left, bottom).
  const double side = io.KeyCtrl ? -1.0 : 1.0;
  if (pressed(keys::kKp1)) camera.yaw = io.KeyCtrl ? kPi : 0.0, camera.pitch = 0.0;
  if (pressed(keys::kKp3)) camera.yaw = side * 0.5 * kPi, camera.pitch = 0.0;
  if (pressed(keys::kKp7)) camera.yaw = 0.0, camera.pitch = side * 89.0 * kDegToRad;
  if (pressed(keys::kKp5)) camera.orthographic = !camera.orthographic;
  if (io.KeyCtrl) return;
  if (pressed(keys::k1)) camera.yaw = 0.0, camera.pitch = 0.0;
  if (pressed(keys::k3)) camera.yaw = 0.5 * kPi, camera.pitch = 0.0;
  if (pressed(keys::k7)) camera.yaw = 0.0, camera.pitch = 89.0 * kDegToRad;
  if (pressed(keys::kF)) frame(editor, editor.selected() >= 0);
  if (pressed(keys::kP) && editor.selected() >= 0) editor.toggle_pin(editor.selected());
  if (pressed(keys::kSpace)) editor.running() && editor.snapshot().state == runtime::RunState::kRunning
                                 ? editor.pause() : editor.play();
  if (editor.dragging()) return;  // PageUp/PageDown set the IK chain then; G and R wait for the drag
  const ImVec2 at = io.MousePos;
  const int width = int(io.DisplaySize.x), height = int(io.DisplaySize.y);
  if (pressed(keys::kG) && !io.KeyAlt) modal_.begin(ModalKind::kGrab, editor, camera, width, height, {at.x, at.y});
  if (pressed(keys::kR) && !io.KeyAlt) modal_.begin(ModalKind::kRotate, editor, camera, width, height, {at.x, at.y});
  if (pressed(keys::kR) && io.KeyAlt && editor.has_character() && editor.selected() > 0) {
    // Alt+R: the joint back to its rest rotation (q = 0), within its limits.
    const rig::Skeleton& skeleton = editor.character().skeleton;
    VecX q = editor.pose();
    for (int c = 0; c < 3; ++c) {
      const int k = 3 * editor.selected() + c;
      if (skeleton.is_free(k)) q[k] = std::clamp(0.0, skeleton.lower(k), skeleton.upper(k));
    }
    if (q != editor.pose()) editor.set_pose(q);
  }
  const double turn = 5.0 * kDegToRad;
  if (repeat(keys::kLeft)) editor.rotate_selected(1, -turn);
  if (repeat(keys::kRight)) editor.rotate_selected(1, turn);
  if (repeat(keys::kUp)) editor.rotate_selected(0, -turn);
  if (repeat(keys::kDown)) editor.rotate_selected(0, turn);
  if (repeat(keys::kPageUp)) editor.rotate_selected(2, turn);
  if (repeat(keys::kPageDown)) editor.rotate_selected(2, -turn);
}

void Viewport::draw_hints(const Editor& editor) {
  const ImGuiIO& io = ImGui::GetIO();
  ImDrawList* draw = ImGui::GetForegroundDrawList();
  auto label = [&](const ImVec2& at, const std::string& text) {
    const ImVec2 size = ImGui::CalcTextSize(text.c_str());
    draw->AddRectFilled(ImVec2(at.x - 4, at.y - 2), ImVec2(at.x + size.x + 4, at.y + size.y + 2),
                        IM_COL32(20, 22, 28, 200), 3.0f);
    draw->AddText(at, IM_COL32(255, 255, 255, 255), text.c_str());
  };
  if (modal_.active() && editor.has_character()) {
    // Along the top of the viewport, right of the Pose panel, as Blender's header shows it.
    label(ImVec2(330.0f, 28.0f), modal_.status_text(editor));
  } else if (editor.dragging() && chain_bones_ > 0 && drag_moved_) {
    char text[80];
    std::snprintf(text, sizeof(text), "IK chain: %d bone%s (wheel or PgUp/PgDn to change)%s", chain_bones_,
                  chain_bones_ == 1 ? "" : "s", blocked_ ? "  blocked" : "");
    label(ImVec2(io.MousePos.x + 18.0f, io.MousePos.y + 14.0f), text);
  }
}

}  // namespace untangle::ui
