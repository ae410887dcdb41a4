// The Solve panel: mode, how far an unfold goes, Play/Pause/Step/Reset, the A/B slots with their
// sources (the current pose, a file, the Poses menu), the stop reason and the live plots.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ui/panels.h"
#include "ui/panels_text.h"
#include "ui/plot_axes.h"

namespace untangle::ui {

namespace {

constexpr float kPlotHeight = 84.0f;
constexpr float kAxisWidth = 34.0f;  // room left of a plot for its tick labels
constexpr int kMaxYTicks = 4, kMaxXTicks = 5;
const ImU32 kAxisColor = IM_COL32(150, 155, 165, 255);

// A line plot of ys over steps xs with both axes ticked and numbered (ImGui 1.86 has no axes).
void plot_with_axes(const char* id, const std::vector<float>& xs, const std::vector<float>& ys, float y_lo,
                    float y_hi, float width) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float line = ImGui::GetTextLineHeight();
  const ImVec2 lo(origin.x + kAxisWidth, origin.y + 4), hi(origin.x + width, origin.y + kPlotHeight);
  ImGui::InvisibleButton(id, ImVec2(width, kPlotHeight + line + 4));
  draw->AddRectFilled(lo, hi, IM_COL32(30, 33, 40, 255));
  draw->AddRect(lo, hi, kAxisColor);
  if (ys.empty() || !(y_hi > y_lo)) return;
  const float x_lo = xs.front(), x_hi = std::max(xs.back(), xs.front() + 1.0f);
  auto at = [&](float x, float y) {
    const float u = (x - x_lo) / (x_hi - x_lo), v = (std::clamp(y, y_lo, y_hi) - y_lo) / (y_hi - y_lo);
    return ImVec2(lo.x + u * (hi.x - lo.x), hi.y - v * (hi.y - lo.y));
  };
  const std::vector<double> yt = nice_ticks(y_lo, y_hi, kMaxYTicks);
  for (double y : yt) {
    const ImVec2 p = at(x_lo, float(y));
    draw->AddLine(ImVec2(lo.x - 3, p.y), ImVec2(hi.x, p.y), IM_COL32(70, 75, 85, 255));
    const std::string label = tick_label(y, yt.size() > 1 ? yt[1] - yt[0] : 1.0);
    draw->AddText(ImVec2(lo.x - 5 - ImGui::CalcTextSize(label.c_str()).x, p.y - 0.5f * line), kAxisColor, label.c_str());
  }
  const std::vector<double> xt = nice_ticks(x_lo, x_hi, kMaxXTicks);
  for (double x : xt) {
    const ImVec2 p = at(float(x), y_lo);
    draw->AddLine(ImVec2(p.x, hi.y), ImVec2(p.x, hi.y + 3), kAxisColor);
    const std::string label = tick_label(x, xt.size() > 1 ? xt[1] - xt[0] : 1.0);
    draw->AddText(ImVec2(p.x - 0.5f * ImGui::CalcTextSize(label.c_str()).x, hi.y + 3), kAxisColor, label.c_str());
  }
  for (std::size_t i = 1; i < ys.size(); ++i)
    draw->AddLine(at(xs[i - 1], ys[i - 1]), at(xs[i], ys[i]), IM_COL32(110, 190, 255, 255), 1.5f);
}

}  // namespace

void Panels::solve_panel(Editor& editor) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float top = ImGui::GetFrameHeight();
  ImGui::SetNextWindowPos(ImVec2(display.x - kSideWidth, top), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(kSideWidth, display.y - top - kStatusHeight - kTimelineHeight), ImGuiCond_Always);
  ImGui::Begin("Solve", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  int mode = editor.mode() == SolveMode::kUnfold ? 0 : 1;
  const auto switch_to = [&](SolveMode m) { guarded(editor, Action::kSwitchMode, [&editor, m] { editor.set_mode(m); }); };
  if (ImGui::RadioButton("Unfold", &mode, 0)) switch_to(SolveMode::kUnfold);
  ImGui::SameLine();
  if (ImGui::RadioButton("Interpolate", &mode, 1)) switch_to(SolveMode::kInterpolate);
  if (editor.mode() == SolveMode::kInterpolate) slot_controls(editor);
  else run_controls(editor);

  const bool running = editor.running() && editor.snapshot().state == runtime::RunState::kRunning;
  if (ImGui::Button(running ? "Pause" : "Play", ImVec2(60, 0))) running ? editor.pause() : editor.solve();
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  play_button_x = 0.5f * (lo.x + hi.x);
  play_button_y = 0.5f * (lo.y + hi.y);
  ImGui::SameLine();
  if (ImGui::Button("Step")) editor.step();
  ImGui::SameLine();
  if (ImGui::Button("Reset")) guarded(editor, Action::kReset, [&editor] { editor.reset(); });
  int spf = editor.steps_per_frame();
  if (ImGui::SliderInt("steps/batch", &spf, 1, 50)) editor.set_steps_per_frame(spf);

  const runtime::Snapshot& snap = editor.snapshot();
  ImGui::Text("state: %s   step %d", editor.view() == View::kEdit ? "editing" : runtime::run_state_name(snap.state),
              snap.step);
  if (!snap.status.empty()) ImGui::TextWrapped("%s", snap.status.c_str());
  repair_report(editor);
  plots(editor);
  if (editor.view() != View::kEdit && ImGui::Button("Use shown pose")) editor.adopt_shown_pose();
  ImGui::End();
}

void Panels::run_controls(Editor& editor) {
  int reach = editor.reach() == Reach::kUntangle ? 0 : 1;
  if (ImGui::RadioButton("Untangle", &reach, 0)) editor.set_reach(Reach::kUntangle);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("stop as soon as every pair is clear by the margin");
  ImGui::SameLine();
  if (ImGui::RadioButton("Unfold fully", &reach, 1)) editor.set_reach(Reach::kUnfoldFully);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("walk on until the energy settles (the paper's behaviour)");
  if (editor.reach() == Reach::kUntangle) {
    float margin = float(editor.untangle_margin_mm());
    ImGui::SetNextItemWidth(140);
    if (ImGui::SliderFloat("margin (mm)", &margin, 1.0f, 100.0f, "%.0f mm")) editor.set_untangle_margin_mm(margin);
  }
  bool only = editor.selection_only();
  const bool can = editor.selected() > 0;
  if (ImGui::Checkbox(can ? "the selection only" : "the selection only (select a joint)", &only)) editor.set_selection_only(only);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("unfold the selected joint and what hangs below it; the rest holds still");
}

void Panels::slot_controls(Editor& editor) {
  for (int s = 0; s < 2; ++s) {
    ImGui::PushID(s);
    if (ImGui::Button(s ? "Set B" : "Set A")) editor.set_slot(s);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("from the current pose");
    ImGui::SameLine();
    if (ImGui::Button("file...")) show_file_dialog(s ? PathDialog::kSlotB : PathDialog::kSlotA, editor.path());
    ImGui::SameLine();
    if (ImGui::BeginCombo("##poses", "Poses", ImGuiComboFlags_NoPreview | ImGuiComboFlags_HeightLarge)) {
      if (ImGui::IsWindowAppearing()) poses_listed_ = false;
      const std::vector<PoseEntry> poses = pose_library();
      for (const PoseEntry& pose : poses)
        if (ImGui::Selectable(pose.label.c_str())) {
          report(editor, editor.set_slot_from_file(s, pose.path), std::string(s ? "B" : "A") + ": " + pose.label);
        }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::TextDisabled("%s", s ? "B" : "A");
    ImGui::PopID();
  }
  for (int s = 0; s < 2; ++s) {
    if (s) ImGui::SameLine();
    if (slot_preview[s]) {
      // GL textures are bottom-up: flip v.
      ImGui::Image(slot_preview[s], ImVec2(112, 112), ImVec2(0, 1), ImVec2(1, 0));
    } else {
      ImGui::Dummy(ImVec2(112, 112));
    }
  }
  for (int s = 0; s < 2; ++s) {
    double c = 0.0;
    if (editor.has_slot(s)) {
      const double e = editor.energy_of(editor.slot(s), &c);
      ImGui::Text("%s: energy %.3g, clearance %.1f mm", s ? "B" : "A", e, 1000.0 * c);
    } else {
      ImGui::TextDisabled("%s: not set", s ? "B" : "A");
    }
  }
  ImGui::TextColored(ImVec4(0.45f, 0.65f, 1.0f, 1.0f), "blue ghost:");
  ImGui::SameLine();
  ImGui::TextWrapped("front B walking toward A (the solid body is front A)");
}

void Panels::plots(const Editor& editor) {
  const std::vector<runtime::Sample>& samples = editor.samples();
  std::vector<float> steps, log_energy, clearance;
  float top = 1.0f, e_lo = FLT_MAX, e_hi = -FLT_MAX;
  for (const runtime::Sample& s : samples) {
    steps.push_back(float(s.step));
    const float e = std::isfinite(s.energy) && s.energy > 0 ? float(std::log10(s.energy)) : 0.0f;
    log_energy.push_back(e);
    e_lo = std::min(e_lo, e);
    e_hi = std::max(e_hi, e);
    clearance.push_back(float(1000.0 * s.min_clearance));
    if (std::isfinite(clearance.back())) top = std::max(top, 1.2f * clearance.back());
  }
  if (!samples.empty() && e_hi - e_lo < 0.01f) e_lo -= 0.05f, e_hi += 0.05f;  // a flat run still shows a line
  const float width = kSideWidth - 20;
  if (samples.empty()) ImGui::Text("energy (log10) by step");
  else ImGui::Text("energy (log10) by step: E %.4g", samples.back().energy);
  plot_with_axes("##energy", steps, log_energy, e_lo, e_hi, width);
  if (samples.empty()) ImGui::Text("min clearance (mm) by step");
  else ImGui::Text("min clearance (mm) by step: %.1f mm", clearance.back());
  // From zero up: how far from touching reads at a glance (autoscale would flatten a steady run).
  plot_with_axes("##clearance", steps, clearance, 0.0f, top, width);
}

}  // namespace untangle::ui
