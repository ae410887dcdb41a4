// The timeline (clips, play, scrub, frame ticks and numbers, Space and Left/Right), the touching
// pairs drawn over the viewport, and the colour legend.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "render/scene_renderer.h"
#include "rig/segment_distance.h"
#include "ui/keys.h"
#include "ui/panels.h"
#include "ui/panels_text.h"

namespace untangle::ui {

namespace {

constexpr float kMinTickPixels = 36.0f;  // frame numbers closer than this would overlap
constexpr std::size_t kMaxDrawnTouching = 3;
const ImU32 kTouchingColor = IM_COL32(255, 60, 60, 255);

ImVec4 rgba(float r, float g, float b) { return ImVec4(r, g, b, 1.0f); }

// A small filled square in `color` and its caption, on one line.
void key(const ImVec4& color, const char* caption) {
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float h = ImGui::GetTextLineHeight();
  ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(at.x, at.y + 2), ImVec2(at.x + h - 4, at.y + h - 2),
                                            ImGui::ColorConvertFloat4ToU32(color));
  ImGui::Dummy(ImVec2(h, h));
  ImGui::SameLine();
  ImGui::TextUnformatted(caption);
}

// Frame ticks and numbers under a slider spanning lo..hi that shows frames 0..last.
void frame_ticks(const ImVec2& lo, const ImVec2& hi, int last) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float grab = ImGui::GetStyle().GrabMinSize;  // the slider's ends sit half a grab inside
  const float x0 = lo.x + 0.5f * grab, x1 = hi.x - 0.5f * grab;
  const int every = tick_step(std::max(last, 1), x1 - x0, kMinTickPixels);
  for (int f = 0; f <= last; f += every) {
    const float x = last > 0 ? x0 + (x1 - x0) * f / last : x0;
    draw->AddLine(ImVec2(x, hi.y), ImVec2(x, hi.y + 4), IM_COL32(170, 175, 185, 255));
    char number[16];
    std::snprintf(number, sizeof(number), "%d", f);
    draw->AddText(ImVec2(x - 0.5f * ImGui::CalcTextSize(number).x, hi.y + 4), IM_COL32(170, 175, 185, 255), number);
  }
}

}  // namespace

void Panels::timeline_panel(Editor& editor) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(0, display.y - kStatusHeight - kTimelineHeight), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(display.x, kTimelineHeight), ImGuiCond_Always);
  ImGui::Begin("Timeline", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  Timeline& t = editor.timeline();
  if (t.clips().empty()) {
    ImGui::TextDisabled("No motion yet: press Play, or open a motion file; its clips come here.");
    ImGui::End();
    return;
  }
  // Left/Right step frames while a motion is shown (Space plays and pauses: Editor::play).
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureKeyboard && !io.KeyCtrl && editor.view() == View::kMotion) {
    if (ImGui::IsKeyPressed(keys::kLeft, true)) editor.step_frames(-1);
    if (ImGui::IsKeyPressed(keys::kRight, true)) editor.step_frames(1);
  }
  const bool shown = editor.view() == View::kMotion;
  ImGui::SetNextItemWidth(200);
  if (ImGui::BeginCombo("##clip", t.clips()[t.current()].name.c_str())) {
    for (int i = 0; i < int(t.clips().size()); ++i)
      if (ImGui::Selectable(t.clips()[i].name.c_str(), i == t.current())) editor.show_clip(i);
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::Button(shown && t.playing ? "||" : ">", ImVec2(30, 0))) {
    if (!shown) editor.show_clip(t.current());
    editor.play();
  }
  ImGui::SameLine();
  if (ImGui::Button("<|")) editor.step_frames(-1);
  ImGui::SameLine();
  if (ImGui::Button("|>")) editor.step_frames(1);
  ImGui::SameLine();
  ImGui::Checkbox("loop", &t.loop);
  ImGui::SameLine();
  const int last = std::max(0, int(t.motion().frames.size()) - 1);
  ImGui::Text("frame %d / %d  %.2f s @ %.0f fps", t.frame(), last, t.time(), t.motion().fps);
  ImGui::SameLine();
  repair_controls(editor);
  ImGui::SameLine();
  ImGui::TextDisabled(shown ? "Space plays/pauses, Left/Right step a frame"
                            : "editing: the viewport shows the edit pose; > shows the clip");

  // The bar: a frame scrubber with ticks and numbers under it.
  ImGui::SetNextItemWidth(display.x - 24.0f);
  int frame = t.frame();
  if (ImGui::SliderInt("##frame", &frame, 0, last, "")) editor.scrub(frame / t.motion().fps);
  span_marks(editor, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  frame_ticks(ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), last);
  ImGui::End();
}

void Panels::touching_overlay(const Editor& editor, const Viewport& viewport) {
  if (!editor.has_character() || editor.view() != View::kEdit) return;
  const std::vector<TouchingPair> pairs = editor.touching();
  if (pairs.empty()) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const int w = int(display.x), h = int(display.y);
  ImDrawList* draw = ImGui::GetBackgroundDrawList();  // over the scene, under the panels
  rig::JointFrames frames;
  rig::forward_kinematics(editor.character().skeleton, editor.pose(), frames);
  const rig::Body& body = editor.body();
  auto pixel = [&](const Vec3& p) {
    const Eigen::Vector2d px = render::project_to_pixel(viewport.camera, w, h, p);
    return ImVec2(float(px.x()), float(px.y()));
  };
  ImVec2 label_at;
  for (std::size_t i = 0; i < std::min(pairs.size(), kMaxDrawnTouching); ++i) {
    const rig::SegmentPair& p = body.pairs[pairs[i].pair];
    for (int s : {p.a, p.b}) {
      // The two capsules' axes, thick, so the pair stands out from the other bones.
      const rig::Segment& seg = body.segments[s];
      draw->AddLine(pixel(rig::segment_start(frames, seg)), pixel(rig::segment_end(frames, seg)), kTouchingColor, 5.0f);
    }
    const rig::Segment &a = body.segments[p.a], &b = body.segments[p.b];
    const rig::ClosestPoints cp = rig::closest_points(rig::segment_start(frames, a), rig::segment_end(frames, a),
                                                      rig::segment_start(frames, b), rig::segment_end(frames, b));
    const ImVec2 at = pixel(0.5 * (cp.on1 + cp.on2));
    draw->AddCircle(at, 14.0f, kTouchingColor, 24, 3.0f);
    // Labels stack downward from the first pair's: touching pairs often share a spot.
    const std::string label = pairs[i].names + " touch";
    const float width = ImGui::CalcTextSize(label.c_str()).x + 8.0f;
    // Under the first spot, stacked, kept clear of the Solve panel on the right.
    if (i == 0) label_at = ImVec2(at.x, at.y + 22.0f);
    const float right = display.x - kSideWidth - 8.0f;
    const ImVec2 lo(std::clamp(label_at.x - 0.5f * width, 8.0f, std::max(8.0f, right - width)),
                    label_at.y + 20.0f * float(i));
    draw->AddRectFilled(lo, ImVec2(lo.x + width, lo.y + 18), IM_COL32(40, 10, 10, 225), 3.0f);
    draw->AddText(ImVec2(lo.x + 4, lo.y + 2), IM_COL32(255, 220, 220, 255), label.c_str());
  }
}

void Panels::legend(const Editor& editor) {
  if (!ImGui::CollapsingHeader("Legend")) return;
  key(rgba(0.9f, 0.9f, 0.95f), "joint");
  key(rgba(1.0f, 0.6f, 0.1f), "selected joint");
  key(rgba(0.2f, 0.85f, 1.0f), "pinned joint, its anchor");
  key(rgba(1.0f, 0.2f, 0.2f), "closest pair at contact ...");
  key(rgba(0.2f, 0.9f, 0.2f), "... 10 cm or more apart");
  key(rgba(1.0f, 0.24f, 0.24f), "touching pair (thick, named)");
  if (editor.mode() == SolveMode::kInterpolate) key(rgba(0.45f, 0.65f, 1.0f), "ghost: front B");
}

}  // namespace untangle::ui
