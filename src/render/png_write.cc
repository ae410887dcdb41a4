#include "render/png_write.h"

#include <stb_image_write.h>

#include <cstdio>

namespace untangle::render {

Status png_write(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<std::size_t>(width) * height * 4) {
    return Status(StatusCode::kInternal, "png_write: the pixel buffer does not match " +
                                             std::to_string(width) + "x" + std::to_string(height) + ".");
  }
  const std::string temp = path + ".tmp";
  if (!stbi_write_png(temp.c_str(), width, height, 4, rgba.data(), width * 4)) {
    std::remove(temp.c_str());
    return io_error(path + ": could not write the PNG (is the folder there and writable?).");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    return io_error(path + ": could not replace the file with the new PNG.");
  }
  return Status::ok();
}

}  // namespace untangle::render
