#pragma once
// An offscreen GL 3.3 core context on Mesa's OSMesa (llvmpipe): renders with no display, for
// screenshots, tests and `--headless`. Rendering goes straight into a buffer we own, stored
// top-down (row 0 is the top of the image), so reading back is a copy.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/status.h"
#include "render/gl_api.h"

namespace untangle::render {

class OsmesaContext {
 public:
  // Creates a core-profile 3.3 (or later) context with a 24-bit depth buffer, width x height
  // pixels, and makes it current. Fails with a sentence when OSMesa cannot give one.
  static StatusOr<std::unique_ptr<OsmesaContext>> create(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }

  // Binds this context and its buffer to the calling thread.
  Status make_current();

  // What GlApi loads from (OSMesaGetProcAddress behind the signature every context shares).
  static void* get_proc(const char* name);

  // Waits for GL to finish and returns width x height RGBA8 pixels, top row first.
  std::vector<std::uint8_t> read_rgba();

 private:
  OsmesaContext() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace untangle::render
