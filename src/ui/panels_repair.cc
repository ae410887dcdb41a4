// Repair mode's panels: the shown clip's penetrating spans in red on the timeline's bar, the
// Repair button with its margin and progress, and the repaired clip's per-span report.
#include <imgui.h>

#include <cstdio>

#include "ui/panels.h"
#include "ui/panels_text.h"

namespace untangle::ui {

namespace {
const ImU32 kSpanColor = IM_COL32(230, 50, 50, 150);
constexpr float kMinSpanPixels = 3.0f;  // a span one frame long still shows
constexpr double kDegreesPerRadian = 57.29577951308232;
}  // namespace

void Panels::span_marks(const Editor& editor, const ImVec2& lo, const ImVec2& hi) {
  const Timeline& t = editor.timeline();
  const double duration = t.motion().duration();
  if (duration <= 0.0) return;
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float grab = ImGui::GetStyle().GrabMinSize;  // as frame_ticks: the ends sit half a grab inside
  const float x0 = lo.x + 0.5f * grab, x1 = hi.x - 0.5f * grab;
  for (const runtime::PenetratingSpan& s : editor.shown_spans()) {
    float a = x0 + float((x1 - x0) * s.t0 / duration), b = x0 + float((x1 - x0) * s.t1 / duration);
    if (b - a < kMinSpanPixels) a -= 0.5f * kMinSpanPixels, b += 0.5f * kMinSpanPixels;
    draw->AddRectFilled(ImVec2(a, lo.y), ImVec2(b, hi.y), kSpanColor);
  }
}

void Panels::repair_controls(Editor& editor) {
  if (editor.repairing()) {
    char label[32];
    std::snprintf(label, sizeof(label), "repairing %.0f%%", 100.0 * editor.repair_progress());
    ImGui::ProgressBar(float(editor.repair_progress()), ImVec2(160, 0), label);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) editor.cancel_repair();
    return;
  }
  if (editor.repair_report()) {
    ImGui::TextColored(ImVec4(0.4f, 0.9f, 0.4f, 1.0f), "repaired; the ghost is the original");
    return;
  }
  if (!editor.can_repair()) return;
  const size_t spans = editor.shown_spans().size();
  if (ImGui::Button("Repair")) editor.start_repair(repair_margin_mm_);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the closest intersection-free version of this clip, as a new clip (solver/repair.h)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70);
  ImGui::InputFloat("mm##repair", &repair_margin_mm_, 0.0f, 0.0f, "%.1f");
  if (repair_margin_mm_ < 0.0f) repair_margin_mm_ = 0.0f;
  ImGui::SameLine();
  if (spans > 0) ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "%zu penetrating span%s", spans, spans == 1 ? "" : "s");
  else ImGui::TextDisabled("no penetration");
}

void Panels::repair_report(const Editor& editor) {
  const Editor::RepairReport* r = editor.repair_report();
  if (!r || !ImGui::CollapsingHeader("Repair report", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (r->clean) ImGui::TextColored(ImVec4(0.4f, 0.9f, 0.4f, 1.0f), "intersection-free: clear by %.1f mm", r->min_clearance * 1000.0);
  else ImGui::TextColored(ImVec4(1.0f, 0.4f, 0.4f, 1.0f), "still penetrates (%.1f mm)", r->min_clearance * 1000.0);
  ImGui::TextDisabled("%.1f s; the ghost is the original", r->seconds);
  if (r->spans.empty()) ImGui::TextUnformatted("nothing to repair: the clip was clear");
  for (size_t i = 0; i < r->spans.size(); ++i) {
    const runtime::RepairSpan& s = r->spans[i];
    ImGui::Separator();
    ImGui::Text("%.2f - %.2f s  %s%s", s.begin, s.end, s.fixed ? "fixed" : "NOT FIXED", s.rerouted ? " (rerouted)" : "");
    ImGui::TextWrapped("%s", r->pair_names[i].c_str());
    ImGui::Text("%d keys changed", s.keys_changed);
    ImGui::Text("largest joint change %.1f deg", s.max_joint_change * kDegreesPerRadian);
    ImGui::Text("largest move %.0f mm", s.max_displacement * 1000.0);
    // How smoothly it plays, before -> after (clip_smoothness.h), as untangle-cli repair reports it.
    ImGui::Text("sharpest corner %.2f -> %.2f rad/s", s.smoothness_before.sharpest_corner, s.smoothness_after.sharpest_corner);
    ImGui::Text("jitter %d -> %d", s.smoothness_before.jitter, s.smoothness_after.jitter);
    ImGui::Text("back-and-forth %.2f -> %.2f rad/s", s.smoothness_before.back_and_forth, s.smoothness_after.back_and_forth);
  }
}

}  // namespace untangle::ui
