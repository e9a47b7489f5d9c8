// Reading the bound framebuffer back and writing it as a PNG (stb_image_write).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rig::render {

// Reads width x height RGB pixels of the bound framebuffer, top row first (GL's rows are
// bottom first). Waits for the GPU (glReadPixels is synchronous).
void ReadPixelsTopDown(int width, int height, std::vector<uint8_t>* rgb);

// Writes RGB pixels (top row first) as a PNG. False with *error on failure.
bool WritePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb, std::string* error);

}  // namespace rig::render
