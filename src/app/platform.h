#pragma once
// The platform seam of the frame loop (after MuJoCo's `simulate`): the loop, the panels and the
// scripted input are the same everywhere; a platform only provides the GL surface and its real
// events. GLFW (window.cc) and OSMesa (headless.cc) implement it.
#include <cstdint>
#include <string>
#include <vector>

#include "render/gl_api.h"

namespace untangle::app {

class EditorApp;

class Platform {
 public:
  virtual ~Platform() = default;
  // The GL functions of the platform's context, which is current for the whole run.
  virtual const render::GlApi& gl() const = 0;
  // A person is at the controls: offer the earlier session's autosave, ask before closing, keep
  // unsaved work in the autosave when the run ends (scripts and tests get none of that).
  virtual bool interactive() const = 0;
  // After the app (and ImGui's context) exists, and before it goes.
  virtual void attach(EditorApp&) {}
  virtual void detach() {}
  // Feeds the platform's real events into ImGui's IO (display size included); files dropped on
  // the window go to `dropped`. Returns true when the user asked to close the window.
  virtual bool poll(std::vector<std::string>* dropped) = 0;
  virtual void framebuffer_size(int* width, int* height) const = 0;
  virtual void set_title(const std::string&) {}
  // The frame just drawn, width x height RGBA8, top row first.
  virtual std::vector<std::uint8_t> read_rgba(int width, int height) const = 0;
  virtual void present() {}
};

}  // namespace untangle::app
