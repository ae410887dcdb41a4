// untangle-bench-editor: frame time of the editor's frame loop (UI + skinned drawing, headless on
// OSMesa/llvmpipe) while the solver thread runs, solver steps per second, and how long each side
// held the channel's lock. On the bench rig and on the 65-joint character with skinned fingers that
// `untangle-cli make-character --fingers` writes. Figures are printed, never asserted.
//   untangle-bench-editor [BENCH_DIR] [FRAMES]   (defaults ../shared/bench, 300)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/editor_app.h"
#include "core/process_memory.h"
#include "io/character_write.h"
#include "mesh/default_character.h"
#include "render/osmesa_context.h"

using namespace untangle;

namespace {

// The character `make-character --fingers` writes: 65 joints in Mixamo's layout, fingers skinned.
std::string write_fingered_character(const std::string& path) {
  mesh::CharacterShape shape;
  shape.fingers = true;
  const Status s = io::save_character_model(mesh::make_default_character(nullptr, shape), path);
  if (!s.is_ok()) std::fprintf(stderr, "untangle-bench-editor: %s\n", s.message().c_str());
  return path;
}

struct Figures {
  int joints = 0;
  double median_ms = 0, p95_ms = 0, worst_ms = 0, steps_per_second = 0, publish_ms = 0, fetch_ms = 0;
};

// glFinish after each frame: GL queues work, and a frame is not done until llvmpipe has drawn it.
// Nothing when the file does not open (the reason on stderr).
std::optional<Figures> run(app::EditorApp& app, const render::GlApi& gl, const std::string& file, int frames) {
  Figures f;
  if (const Status opened = app.open(file); !opened.is_ok()) {
    std::fprintf(stderr, "untangle-bench-editor: %s\n", opened.message().c_str());
    return std::nullopt;
  }
  ui::Editor& editor = app.editor();
  f.joints = editor.character().skeleton.joint_count();
  editor.set_steps_per_frame(4);
  std::vector<double> ms;
  const int width = 1280, height = 800;
  ImGui::GetIO().DisplaySize = ImVec2(width, height);
  long steps = 0;
  int last_step = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) {
    if (!editor.running() && editor.view() != ui::View::kSolving) {
      editor.reset();
      editor.play();  // keep the solver busy for the whole measurement
    }
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    const auto t = std::chrono::steady_clock::now();
    app.frame(width, height, 1.0 / 60.0);
    gl.finish();
    // The first frames compile shaders and upload the mesh: not what a person waits on each frame.
    if (i >= 10) ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count());
    const int step = editor.snapshot().step;
    steps += step >= last_step ? step - last_step : step;  // a restarted run counts from 0
    last_step = step;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::sort(ms.begin(), ms.end());
  f.median_ms = ms[ms.size() / 2];
  f.p95_ms = ms[ms.size() * 95 / 100];
  f.worst_ms = ms.back();
  f.steps_per_second = steps / seconds;
  const runtime::LockTimes lock = editor.lock_times();
  f.publish_ms = lock.max_publish_ms;
  f.fetch_ms = lock.max_fetch_ms;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  untangle::keep_freed_memory();  // as the editor's own main does
  if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("usage: untangle-bench-editor [BENCH_DIR] [FRAMES]\n\n"
                "Frame times of the editor's frame loop (headless, OSMesa) while the solver runs, on the bench's\n"
                "unfold/pose_000 and on a 65-joint character with fingers. BENCH_DIR defaults to ../shared/bench\n"
                "(run from the project root), FRAMES to 300 (at least 10).\n");
    return 0;
  }
  const std::string bench = argc > 1 ? argv[1] : "../shared/bench";
  const int frames = argc > 2 ? std::max(10, std::atoi(argv[2])) : 300;
  auto context = render::OsmesaContext::create(1280, 800);
  if (!context.is_ok()) {
    std::fprintf(stderr, "untangle-bench-editor: %s\n", context.status().message().c_str());
    return 3;
  }
  render::GlApi gl;
  if (!render::load_gl_api(&render::OsmesaContext::get_proc, gl).is_ok()) return 3;
  auto app = app::EditorApp::create(gl, "");
  if (!app.is_ok()) {
    std::fprintf(stderr, "untangle-bench-editor: %s\n", app.status().message().c_str());
    return 3;
  }
  const std::string fingered = (std::filesystem::temp_directory_path() / "untangle_bench_65_joints.glb").string();
  std::printf("editor frame loop, headless 1280x800 on OSMesa (llvmpipe), solver running at 4 steps per frame, %d frames (the first 10 not counted)\n",
              frames);
  std::printf("%-22s %6s %10s %10s %10s %12s %13s %11s\n", "rig", "joints", "median ms", "p95 ms", "worst ms",
              "solver st/s", "publish ms*", "fetch ms*");
  for (const auto& [label, file] : {std::pair<std::string, std::string>{"bench unfold/pose_000", bench + "/unfold/pose_000.glb"},
                                    {"65 joints, fingers", write_fingered_character(fingered)}}) {
    const std::optional<Figures> measured = run(**app, gl, file, frames);
    if (!measured) {
      std::printf("%-22s not measured: the file did not open (above)\n", label.c_str());
      continue;
    }
    const Figures& f = *measured;
    std::printf("%-22s %6d %10.2f %10.2f %10.2f %12.0f %13.3f %11.3f\n", label.c_str(), f.joints, f.median_ms, f.p95_ms,
                f.worst_ms, f.steps_per_second, f.publish_ms, f.fetch_ms);
  }
  std::printf("* longest the lock was held by the solver (publish) and the UI (fetch). Targets: 16.7 ms a frame, "
              "lock < 0.1 ms.\n");
  app->reset();
  return 0;
}
