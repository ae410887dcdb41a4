#pragma once
// Reading a PNG back as RGBA8, top row first: golden-image tests compare frames against files.
#include <cstdint>
#include <string>
#include <vector>

#include "core/status.h"

namespace untangle::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width*height*4, top row first
};

StatusOr<Image> png_read(const std::string& path);

}  // namespace untangle::render
