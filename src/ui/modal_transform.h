#pragma once
// Blender's modal keys on the selected joint: G grabs it (the limb IK follows the pointer), R
// rotates it (the pointer's angle around the joint). While one runs: X, Y, Z constrain it (G:
// the world axis; R: the joint's own x, y, z coordinate, as the gizmo's rings), typed digits set
// the amount (metres for G, degrees for R: "R X 30 Enter"), Enter or a left click confirms,
// Escape or a right click puts the pose back. Reads ImGui's IO like the viewport.
#include <string>

#include <Eigen/Core>

#include "render/scene_renderer.h"
#include "ui/editor.h"

namespace untangle::ui {

enum class ModalKind { kNone, kGrab, kRotate };

class ModalTransform {
 public:
  bool active() const { return kind_ != ModalKind::kNone; }
  ModalKind kind() const { return kind_; }
  int axis() const { return axis_; }  // -1: free
  const std::string& typed() const { return typed_; }

  // Starts G or R on the selected joint at the pointer; false (nothing starts) without a
  // selected joint that can move.
  bool begin(ModalKind kind, Editor& editor, const render::OrbitCamera& camera, int width, int height,
             const Eigen::Vector2d& mouse);
  // Once a frame while active: keys and pointer, then the joint moves; ends itself on confirm or
  // cancel.
  void update(Editor& editor, const render::OrbitCamera& camera, int width, int height);
  // The header line shown while it runs ("Rotate  x  30 deg  (Enter: confirm, Esc: cancel)").
  std::string status_text(const Editor& editor) const;

 private:
  void read_keys();
  void apply(Editor& editor, const render::OrbitCamera& camera, int width, int height, bool pass_through);
  // The amount typed so far (metres or degrees), false while nothing usable is typed.
  bool typed_value(double* value) const;
  // R without an axis: the joint's coordinate whose axis points most along the view.
  int rotate_axis(const Editor& editor, const render::OrbitCamera& camera) const;

  ModalKind kind_ = ModalKind::kNone;
  int axis_ = -1;
  std::string typed_;
  Eigen::Vector2d start_mouse_ = Eigen::Vector2d::Zero();
  Vec3 start_point_ = Vec3::Zero();  // the joint where the grab began
  VecX start_pose_;
  bool confirm_ = false, cancel_ = false;
};

}  // namespace untangle::ui
