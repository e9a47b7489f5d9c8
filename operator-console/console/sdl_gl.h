// The few OpenGL entry points an SDL2 + Dear ImGui window needs besides ImGui's back end (which
// has its own loader), fetched from the SDL context so that the program does not link libGL;
// and the frame read back as RGB rows, top row first (for screenshots). Used by the operator
// console's window and the instructor's window. Call on the thread of the current GL context.
#pragma once

#include <SDL2/SDL.h>
#include <SDL2/SDL_opengl.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace rig::console {

struct SdlGl {
  void(APIENTRY* Viewport)(GLint, GLint, GLsizei, GLsizei) = nullptr;
  void(APIENTRY* ClearColor)(GLfloat, GLfloat, GLfloat, GLfloat) = nullptr;
  void(APIENTRY* Clear)(GLbitfield) = nullptr;
  void(APIENTRY* PixelStorei)(GLenum, GLint) = nullptr;
  void(APIENTRY* ReadPixels)(GLint, GLint, GLsizei, GLsizei, GLenum, GLenum, void*) = nullptr;
  void(APIENTRY* Flush)() = nullptr;
  GLsync(APIENTRY* FenceSync)(GLenum, GLbitfield) = nullptr;
  GLenum(APIENTRY* ClientWaitSync)(GLsync, GLbitfield, GLuint64) = nullptr;
  void(APIENTRY* DeleteSync)(GLsync) = nullptr;

  // False if the context lacks one of them.
  bool Load() {
    Viewport = reinterpret_cast<decltype(Viewport)>(SDL_GL_GetProcAddress("glViewport"));
    ClearColor = reinterpret_cast<decltype(ClearColor)>(SDL_GL_GetProcAddress("glClearColor"));
    Clear = reinterpret_cast<decltype(Clear)>(SDL_GL_GetProcAddress("glClear"));
    PixelStorei = reinterpret_cast<decltype(PixelStorei)>(SDL_GL_GetProcAddress("glPixelStorei"));
    ReadPixels = reinterpret_cast<decltype(ReadPixels)>(SDL_GL_GetProcAddress("glReadPixels"));
    Flush = reinterpret_cast<decltype(Flush)>(SDL_GL_GetProcAddress("glFlush"));
    FenceSync = reinterpret_cast<decltype(FenceSync)>(SDL_GL_GetProcAddress("glFenceSync"));
    ClientWaitSync = reinterpret_cast<decltype(ClientWaitSync)>(SDL_GL_GetProcAddress("glClientWaitSync"));
    DeleteSync = reinterpret_cast<decltype(DeleteSync)>(SDL_GL_GetProcAddress("glDeleteSync"));
    return Viewport && ClearColor && Clear && PixelStorei && ReadPixels && Flush && FenceSync && ClientWaitSync &&
           DeleteSync;
  }

  // The frame just drawn, width x height RGB, top row first, into *out (resized).
  void ReadRgb(int width, int height, std::vector<uint8_t>* out) const {
    const size_t row = static_cast<size_t>(width) * 3;
    std::vector<uint8_t> bottom_up(row * static_cast<size_t>(height));
    PixelStorei(GL_PACK_ALIGNMENT, 1);
    ReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
    out->resize(bottom_up.size());
    for (int y = 0; y < height; ++y) {
      std::copy_n(bottom_up.data() + row * static_cast<size_t>(height - 1 - y), row, out->data() + row * static_cast<size_t>(y));
    }
  }
};

}  // namespace rig::console
