#include "render/png_read.h"

// Debian's libstb already holds the implementation: no STB_IMAGE_IMPLEMENTATION here.
#include <stb_image.h>

namespace untangle::render {

StatusOr<Image> png_read(const std::string& path) {
  int width = 0, height = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &width, &height, &channels, 4);
  if (data == nullptr) return io_error(path + ": cannot read the image (" + stbi_failure_reason() + ").");
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(data, data + std::size_t(width) * height * 4);
  stbi_image_free(data);
  return image;
}

}  // namespace untangle::render
