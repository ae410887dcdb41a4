#include "app/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>

#include "app/editor_app.h"
#include "io/atomic_file.h"
#include "render/png_write.h"
#include "rig/forward_kinematics.h"
#include "ui/keys.h"

namespace untangle::app {
namespace {

constexpr double kFirstFrameSeconds = 1.0 / 60.0;  // dt of the first frame (no earlier one to measure)

void report(const Status& s) { std::fprintf(stderr, "untangle: %s\n", s.message().c_str()); }

// The flags that set the editor up once the file is open; false when one named a bad file.
bool apply_start_flags(EditorApp& app, const RunOptions& options) {
  ui::Editor& editor = app.editor();
  bool ok = true;
  if (options.steps_per_frame > 0) editor.set_steps_per_frame(options.steps_per_frame);
  for (const std::string& name : options.pins) {
    const int j = editor.has_character() ? editor.character().skeleton.find(name) : -1;
    if (j < 0) std::fprintf(stderr, "untangle: no joint '%s' to pin.\n", name.c_str());
    else editor.toggle_pin(j);
  }
  if (!options.select.empty() && editor.has_character()) editor.select(editor.character().skeleton.find(options.select));
  if (!options.interpolate_to.empty()) {
    editor.set_mode(ui::SolveMode::kInterpolate);
    editor.set_slot(0);
    Status s = editor.set_slot_from_file(1, options.interpolate_to);
    if (!s.is_ok()) {
      report(s);
      ok = false;
    }
  }
  if (options.play) editor.play();
  return ok;
}

// The character a key types as a keyboard would send it with the key (text input), 0 for none.
ImWchar typed_character(int key, bool shift) {
  namespace k = ui::keys;
  if (key >= k::kA && key <= k::kZ) return ImWchar((shift ? 'A' : 'a') + (key - k::kA));
  if (key >= k::k0 && key <= k::k9) return ImWchar('0' + (key - k::k0));
  if (key >= k::kKp0 && key <= k::kKp9) return ImWchar('0' + (key - k::kKp0));
  if (key == k::kMinus || key == k::kKpSubtract) return '-';
  if (key == k::kPeriod || key == k::kKpDecimal) return '.';
  if (key == k::kSpace) return ' ';
  return 0;
}

// The script's input for this frame, over whatever the platform fed in.
void apply_scripted_input(const ScriptedInput& in, ImGuiIO& io) {
  if (in.pointer_set) io.MousePos = ImVec2(float(in.x), float(in.y));
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.buttons[b];
  io.KeyCtrl = in.mods.ctrl;
  io.KeyShift = in.mods.shift;
  io.KeyAlt = in.mods.alt;
  io.KeySuper = in.mods.super;
  if (in.key_down >= 0) {
    io.KeysDown[in.key_down] = true;
    const bool command = in.mods.ctrl || in.mods.alt || in.mods.super;  // shortcuts type nothing
    if (const ImWchar c = typed_character(in.key_down, in.mods.shift); c != 0 && !command) io.AddInputCharacter(c);
  }
  if (in.key_up >= 0) io.KeysDown[in.key_up] = false;
  io.MouseWheel += float(in.wheel);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\u%04x", c);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// After the last frame: the pose to --save-pose and, for a person, the autosave's fate.
int finish(Platform& platform, EditorApp& app, const RunOptions& options) {
  int code = 0;
  ui::Editor& editor = app.editor();
  if (!options.save_pose.empty()) {
    Status s = editor.has_character() ? editor.save_pose(options.save_pose)
                                      : invalid_input(options.save_pose + ": no pose to save (nothing is open).");
    if (!s.is_ok()) {
      report(s);
      code = 2;
    }
  }
  if (!platform.interactive()) return code;
  // A clean exit (nothing unsaved, or the user discarded it) needs no autosave next time; an
  // exit with unsaved work (--frames ran out) keeps it for the next start to offer.
  if (app.panels().autosave_unanswered()) {
    // Keep the earlier session's autosave: the user has not said what to do with it.
  } else if (!editor.dirty() || app.panels().discarded()) {
    editor.discard_autosave();
  } else {
    editor.autosave_now();
  }
  return code;
}

}  // namespace

int planned_frames(const RunOptions& options) {
  int script = 0;
  for (const ScriptEvent& e : options.events) script += e.frames;
  if (options.mouse_x >= 0.0 && options.mouse_y >= 0.0) script += 1;
  // --seconds alone is at least one frame: the time is what it asks for.
  if (options.frames > 0 || options.seconds > 0.0) return std::max({options.frames, script, 1});
  if (options.has_events) return std::max(script, 1);
  return options.headless ? std::max(script, 1) : 0;
}

std::string joints_json(EditorApp& app, int width, int height) {
  const ui::Editor& editor = app.editor();
  std::ostringstream out;
  out << "{";
  if (editor.has_character()) {
    const rig::Skeleton& skeleton = editor.character().skeleton;
    const std::vector<Vec3> positions = rig::joint_positions(skeleton, editor.shown_pose());
    char xy[64];
    for (int j = 0; j < skeleton.joint_count(); ++j) {
      const Eigen::Vector2d px = render::project_to_pixel(app.viewport().camera, width, height, positions[j]);
      std::snprintf(xy, sizeof(xy), "[%.2f, %.2f]", px.x(), px.y());
      out << (j ? ",\n " : "\n ") << json_string(skeleton.joint(j).name) << ": " << xy;
    }
  }
  out << "\n}\n";
  return out.str();
}

namespace {

// A failed output or input of the run: said on stderr, and the run ends with exit code 2.
void note_failure(const Status& s, int* code) {
  if (s.is_ok()) return;
  report(s);
  *code = 2;
}

// The file and the start-up flags; 2 when one of them named something unreadable.
int start(Platform& platform, EditorApp& app, const RunOptions& options) {
  int code = 0;
  app.panels().asset_dirs = {"assets", options.asset_dir};
  // On failure the UI shows it too (it stays running with nothing open); the exit code tells scripts.
  if (!options.file.empty()) note_failure(app.open(options.file), &code);
  if (platform.interactive() && app.editor().autosave_available()) app.panels().offer_autosave();
  if (!apply_start_flags(app, options)) code = 2;
  return code;
}

// The script, with --mouse as a first `move`.
EventPlayer script_of(const RunOptions& options) {
  std::vector<ScriptEvent> events = options.events;
  if (options.mouse_x >= 0.0 && options.mouse_y >= 0.0) {
    ScriptEvent rest;
    rest.kind = EventKind::kMove;
    rest.x1 = options.mouse_x, rest.y1 = options.mouse_y;
    events.insert(events.begin(), rest);
  }
  return EventPlayer(std::move(events));
}

}  // namespace

int run_frame_loop(Platform& platform, const RunOptions& options) {
  auto created = EditorApp::create(platform.gl(), options.state_dir);
  if (!created.is_ok()) {
    report(created.status());
    return 3;
  }
  EditorApp& app = **created;
  platform.attach(app);
  int code = start(platform, app, options);
  EventPlayer player = script_of(options);
  const int frames = planned_frames(options);
  std::string title;
  std::vector<std::string> dropped;
  auto last = std::chrono::steady_clock::now();
  const auto started = last;
  auto ran_long_enough = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >= options.seconds;
  };
  for (int f = 0;; ++f) {
    const bool close_asked = platform.poll(&dropped);
    // A drop asks first when it would replace unsaved work (the panels' question).
    for (const std::string& path : dropped) app.panels().request_open(app.editor(), app.viewport(), path);
    dropped.clear();
    if (close_asked) app.panels().request_close(app.editor());
    if (app.panels().quit()) break;
    if (std::string now_title = app.editor().window_title(); now_title != title) {
      title = std::move(now_title);
      platform.set_title(title);
    }
    const auto now = std::chrono::steady_clock::now();
    double dt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (f == 0 || dt <= 0.0) dt = kFirstFrameSeconds;
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = float(dt);
    if (!player.done()) apply_scripted_input(player.next_frame(), io);
    int fb_width = 0, fb_height = 0;
    platform.framebuffer_size(&fb_width, &fb_height);
    app.frame(fb_width, fb_height, dt);
    if (f == 0 && !options.joints_json.empty()) {
      const std::string json = joints_json(app, int(io.DisplaySize.x), int(io.DisplaySize.y));
      note_failure(io::write_file_atomically(options.joints_json, json), &code);
    }
    // Decided before the screenshot, so that the shot is of the frame the run ends on.
    const bool final_frame = frames > 0 && f + 1 >= frames && ran_long_enough();
    if (final_frame && !options.screenshot.empty()) {
      note_failure(render::png_write(options.screenshot, fb_width, fb_height, platform.read_rgba(fb_width, fb_height)),
                   &code);
    }
    platform.present();
    if (final_frame) break;
  }
  const int finished = finish(platform, app, options);
  platform.detach();
  created->reset();  // GL objects go while the context is current
  return code != 0 ? code : finished;
}

}  // namespace untangle::app
