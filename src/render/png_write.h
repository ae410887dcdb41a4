#pragma once
// Saving a frame: RGBA8 pixels, top row first (what OsmesaContext::read_rgba gives), as PNG.
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"

namespace untangle::render {

// rgba  width*height*4 bytes, top row first. Written beside `path` and renamed over it, so an
// existing file is never left half written.
Status png_write(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba);

}  // namespace untangle::render
