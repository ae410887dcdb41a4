#pragma once
// The 3D viewport's interaction, read from ImGui's IO so the window, the headless loop and the
// tests drive it alike: Blender's camera (middle-drag orbit, shift-middle pan, wheel zoom, 1/3/7
// front/side/top, F frame; alt-left-drag orbit for laptops), click to select a joint, drag it
// (collision-aware; hold Ctrl to pass through; the wheel or PageUp/PageDown lengthen or shorten
// the IK chain meanwhile), Blender's modal G/R keys (modal_transform.h), Alt+R clears the joint's
// rotation, Ctrl+numpad 1/3/7 the opposite views, numpad 5 orthographic, shortcuts for undo,
// pins and play.
#include "render/scene_renderer.h"
#include "ui/editor.h"
#include "ui/modal_transform.h"
#include "ui/rotate_gizmo.h"

namespace untangle::ui {

struct ViewportToggles {
  bool mesh = true;       // the skinned mesh (when the file has one)
  bool capsules = false;  // the solver's bodies
  bool joints = true;     // joints and bones
  bool clearance = true;  // closest pairs coloured by clearance
  bool gizmo = true;      // the rotate gizmo on the selected joint
};

class Viewport {
 public:
  render::OrbitCamera camera;
  ViewportToggles toggles;
  double floor_height = 0.0;

  // Frames the whole body (selected_only: the selected joint) keeping the view direction.
  void frame(const Editor& editor, bool selected_only);
  // Called once per frame after the panels, with the framebuffer size in ImGui's pixels.
  void handle_input(Editor& editor, int width, int height);
  bool last_drag_blocked() const { return blocked_; }
  // The rotate gizmo (rings of the selected joint's x, y, z coordinates; drag one to turn it).
  // Draws it into ImGui's background list (over the scene, under the panels); after handle_input.
  void draw_gizmo(const Editor& editor, int width, int height);
  const RotateGizmo& gizmo() const { return gizmo_; }
  // Words on the viewport: the IK chain's length while a joint is dragged, the modal G/R header.
  void draw_hints(const Editor& editor);
  const ModalTransform& modal() const { return modal_; }
  // Bones the drag IK moves in the drag under way (the wheel or PageUp/PageDown change it).
  int chain_bones() const { return chain_bones_; }
  int hovered_ring() const { return hovered_ring_; }
  int turning_ring() const { return turning_; }  // -1 unless a ring is being dragged

 private:
  // The drag of a joint under way (button held), after the press that selected it.
  void continue_drag(Editor& editor, int width, int height);
  // The wheel or PageUp/PageDown while dragging: one bone more or less in the IK chain.
  void change_chain(const Editor& editor, int bones);
  void handle_keys(Editor& editor);
  // Places the gizmo on the selected joint of the edit pose; false when there is none to show.
  bool place_gizmo(const Editor& editor, int width, int height);

  RotateGizmo gizmo_;
  int hovered_ring_ = -1, turning_ = -1;
  double turn_target_ = 0.0;  // the coordinate value the drag asks for (within limits)
  Vec3 drag_point_ = Vec3::Zero();  // where the dragged joint should go, on the view plane
  // A press selects; the pose changes only once the pointer has moved this far from the press
  // (pixels), as in Blender: a click that means "select" never moves a limb.
  static constexpr double kDragThreshold = 4.0;
  // A press this close to the selected joint's dot (pixels) grabs the joint, not a gizmo ring.
  static constexpr double kDotPickPixels = 8.0;
  Eigen::Vector2d press_at_ = Eigen::Vector2d::Zero();
  bool drag_moved_ = false;
  bool blocked_ = false;
  bool orbiting_ = false;
  ModalTransform modal_;
  int chain_bones_ = 0;  // 0: no joint drag under way
};

}  // namespace untangle::ui
