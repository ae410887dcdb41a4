#include "ui/modal_transform.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "rig/euler.h"
#include "rig/forward_kinematics.h"
#include "ui/keys.h"
#include "ui/picking.h"

namespace untangle::ui {
namespace {

bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

// Angle of the pointer around `center` on screen, counter-clockwise as seen (pixel y points down).
double screen_angle(const Eigen::Vector2d& center, const Eigen::Vector2d& at) {
  return std::atan2(-(at.y() - center.y()), at.x() - center.x());
}

}  // namespace

bool ModalTransform::begin(ModalKind kind, Editor& editor, const render::OrbitCamera&, int, int,
                           const Eigen::Vector2d& mouse) {
  if (kind == ModalKind::kNone || active() || !editor.has_character() || editor.selected() <= 0 ||
      editor.dragging())
    return false;
  if (editor.view() != View::kEdit) editor.adopt_shown_pose();
  editor.begin_drag();
  if (!editor.dragging()) return false;
  kind_ = kind;
  axis_ = -1;
  typed_.clear();
  confirm_ = cancel_ = false;
  start_mouse_ = mouse;
  start_pose_ = editor.pose();
  start_point_ = rig::joint_positions(editor.character().skeleton, start_pose_)[editor.selected()];
  return true;
}

void ModalTransform::read_keys() {
  for (int a = 0; a < 3; ++a) {
    // A second press of the same axis frees the transform again.
    if (pressed(keys::kX + a)) axis_ = axis_ == a ? -1 : a;
  }
  // The value from the characters typed this frame, in the order typed (keys held down are
  // seen once a frame, so "25" typed fast could come as both keys in one frame).
  const ImGuiIO& io = ImGui::GetIO();
  for (const ImWchar c : io.InputQueueCharacters) {
    if (c >= '0' && c <= '9') typed_ += char(c);
    if (c == '.' && typed_.find('.') == std::string::npos) typed_ += '.';
    if (c == '-') typed_ = !typed_.empty() && typed_[0] == '-' ? typed_.substr(1) : "-" + typed_;
  }
  if (pressed(keys::kBackspace) && !typed_.empty()) typed_.pop_back();
  if (pressed(keys::kEnter) || pressed(keys::kKpEnter) || io.MouseClicked[0]) confirm_ = true;
  if (pressed(keys::kEscape) || io.MouseClicked[1]) cancel_ = true;
}

bool ModalTransform::typed_value(double* value) const {
  if (typed_.empty() || typed_ == "-" || typed_ == "." || typed_ == "-.") return false;
  *value = std::strtod(typed_.c_str(), nullptr);
  return true;
}

int ModalTransform::rotate_axis(const Editor& editor, const render::OrbitCamera& camera) const {
  if (axis_ >= 0) return axis_;
  rig::JointFrames frames;
  rig::forward_kinematics(editor.character().skeleton, start_pose_, frames);
  const int j = editor.selected();
  const Vec3 view = (frames.position[j] - camera.eye()).normalized();
  int best = -1;
  double best_dot = -1.0;
  for (int a = 0; a < 3; ++a) {
    if (!editor.character().skeleton.is_free(3 * j + a)) continue;
    const double d = std::abs(frames.axes[j].col(a).normalized().dot(view));
    if (d > best_dot) best = a, best_dot = d;
  }
  return best;
}

void ModalTransform::apply(Editor& editor, const render::OrbitCamera& camera, int width, int height,
                           bool pass_through) {
  const ImGuiIO& io = ImGui::GetIO();
  const Eigen::Vector2d mouse(io.MousePos.x, io.MousePos.y);
  const rig::Skeleton& skeleton = editor.character().skeleton;
  const int j = editor.selected();
  double value = 0.0;
  const bool typed = typed_value(&value);
  if (kind_ == ModalKind::kGrab) {
    Vec3 offset;
    if (typed) {
      offset = value * Vec3::Unit(axis_ >= 0 ? axis_ : 0);  // Blender: a typed amount goes along x unless told
    } else {
      const Vec3 from = view_plane_point(camera_ray(camera, width, height, start_mouse_), camera, start_point_);
      const Vec3 to = view_plane_point(camera_ray(camera, width, height, mouse), camera, start_point_);
      offset = to - from;
      if (axis_ >= 0) offset = offset.dot(Vec3::Unit(axis_)) * Vec3::Unit(axis_);
    }
    editor.drag_to(start_point_ + offset, pass_through);
    return;
  }
  const int axis = rotate_axis(editor, camera);
  if (axis < 0) return;
  double amount = typed ? value * kDegToRad : 0.0;
  if (!typed) {
    rig::JointFrames frames;
    rig::forward_kinematics(skeleton, start_pose_, frames);
    const Eigen::Vector2d center = render::project_to_pixel(camera, width, height, frames.position[j]);
    // Seen from the side the axis points to, a positive turn is counter-clockwise.
    const double facing = frames.axes[j].col(axis).dot(camera.eye() - frames.position[j]) >= 0.0 ? 1.0 : -1.0;
    amount = facing * rig::wrap_angle(screen_angle(center, mouse) - screen_angle(center, start_mouse_));
  }
  // The other coordinates go back to where they began (the axis may have changed midway).
  for (int a = 0; a < 3; ++a) {
    const int k = 3 * j + a;
    if (!skeleton.is_free(k)) continue;
    const double want = start_pose_[k] + (a == axis ? amount : 0.0);
    if (want != editor.pose()[k]) editor.turn_selected(a, want - editor.pose()[k], pass_through);
  }
}

void ModalTransform::update(Editor& editor, const render::OrbitCamera& camera, int width, int height) {
  if (!active()) return;
  if (!editor.dragging() || !editor.has_character()) {  // something else ended it (undo, a file)
    kind_ = ModalKind::kNone;
    return;
  }
  read_keys();
  if (cancel_) {
    editor.cancel_drag();
    kind_ = ModalKind::kNone;
    return;
  }
  apply(editor, camera, width, height, ImGui::GetIO().KeyCtrl);
  if (confirm_) {
    editor.end_drag();
    kind_ = ModalKind::kNone;
  }
}

std::string ModalTransform::status_text(const Editor& editor) const {
  if (!active()) return "";
  const char* axes = "xyz";
  std::string text = kind_ == ModalKind::kGrab ? "Grab" : "Rotate";
  if (axis_ >= 0) text += std::string("  along ") + (kind_ == ModalKind::kGrab ? char('X' + axis_) : axes[axis_]);
  if (!typed_.empty()) text += "  " + typed_ + (kind_ == ModalKind::kGrab ? " m" : " deg");
  char joint[96];
  std::snprintf(joint, sizeof(joint), "  %s", editor.character().skeleton.joint(editor.selected()).name.c_str());
  return text + joint + "   (X/Y/Z axis, type a value, Enter confirm, Esc cancel)";
}

}  // namespace untangle::ui
