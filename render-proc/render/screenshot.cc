#include "render/screenshot.h"

#include <cstring>

#include "render/gl.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace rig::render {

void ReadPixelsTopDown(int width, int height, std::vector<uint8_t>* rgb) {
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<uint8_t> bottom_up(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  rgb->resize(bottom_up.size());
  for (int y = 0; y < height; ++y) {
    std::memcpy(rgb->data() + static_cast<size_t>(y) * row,
                bottom_up.data() + static_cast<size_t>(height - 1 - y) * row, row);
  }
}

bool WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb, std::string* error) {
  if (rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3) {
    *error = "pixel buffer does not match " + std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  if (!stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3)) {
    *error = "cannot write PNG '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace rig::render
