#include "ui/viewport.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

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

void Viewport::handle_input(Editor& editor, int width, int height) {
  ImGuiIO& io = ImGui::GetIO();
  if (width <= 0 || height <= 0) return;
  const bool mouse_free = !io.WantCaptureMouse || editor.dragging();
  const Eigen::Vector2d mouse(io.MousePos.x, io.MousePos.y);
  const double dx = io.MouseDelta.x, dy = io.MouseDelta.y;
  const bool mouse_valid = io.MousePos.x > -1e30f;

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
    if (io.MouseWheel != 0.0f) camera.distance *= std::pow(0.88, io.MouseWheel);
  }

  // --- selection and dragging ---
  if (editor.has_character() && mouse_valid) {
    if (mouse_free && io.MouseClicked[0] && !io.KeyAlt) {
      rig::JointFrames frames;
      rig::forward_kinematics(editor.character().skeleton, editor.shown_pose(), frames);
      const Ray ray = camera_ray(camera, width, height, mouse);
      const int joint = pick_joint(ray, editor.body(), frames, 0.012 * camera.distance);
      editor.select(joint);
      if (joint > 0) {
        if (editor.view() != View::kEdit) editor.adopt_shown_pose();
        editor.begin_drag();
        drag_point_ = frames.position[joint];
      }
    }
    if (editor.dragging()) {
      if (io.MouseDown[0]) {
        if (dx != 0.0 || dy != 0.0) {
          drag_point_ = view_plane_point(camera_ray(camera, width, height, mouse), camera, drag_point_);
        }
        // Every frame, not only on motion: a blocked limb keeps sliding toward the cursor.
        blocked_ = editor.drag_to(drag_point_, io.KeyCtrl).blocked;
      } else {
        editor.end_drag();
        blocked_ = false;
      }
    }
  }

  // --- shortcuts ---
  if (io.WantCaptureKeyboard) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  auto repeat = [](int key) { return ImGui::IsKeyPressed(key, true); };
  if (io.KeyCtrl && pressed(keys::kZ)) io.KeyShift ? editor.redo() : editor.undo();
  if (io.KeyCtrl && pressed(keys::kY)) editor.redo();
  if (io.KeyCtrl) return;
  if (pressed(keys::k1) || pressed(keys::kKp1)) camera.yaw = 0.0, camera.pitch = 0.0;
  if (pressed(keys::k3) || pressed(keys::kKp3)) camera.yaw = 0.5 * kPi, camera.pitch = 0.0;
  if (pressed(keys::k7) || pressed(keys::kKp7)) camera.yaw = 0.0, camera.pitch = 89.0 * kDegToRad;
  if (pressed(keys::kF)) frame(editor, editor.selected() >= 0);
  if (pressed(keys::kP) && editor.selected() >= 0) editor.toggle_pin(editor.selected());
  if (pressed(keys::kSpace)) editor.running() && editor.snapshot().state == runtime::RunState::kRunning
                                 ? editor.pause() : editor.play();
  const double turn = 5.0 * kDegToRad;
  if (repeat(keys::kLeft)) editor.rotate_selected(1, -turn);
  if (repeat(keys::kRight)) editor.rotate_selected(1, turn);
  if (repeat(keys::kUp)) editor.rotate_selected(0, -turn);
  if (repeat(keys::kDown)) editor.rotate_selected(0, turn);
  if (repeat(keys::kPageUp)) editor.rotate_selected(2, turn);
  if (repeat(keys::kPageDown)) editor.rotate_selected(2, -turn);
}

}  // namespace untangle::ui
