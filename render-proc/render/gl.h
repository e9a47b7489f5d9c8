// The one place that includes the OpenGL headers.
//
// GL entry points: we link glvnd's libOpenGL and use the prototypes of glcorearb.h
// (GL_GLEXT_PROTOTYPES). glvnd exports every core function from libOpenGL and dispatches it
// to whatever context is current on the thread, EGL (headless) or GLX (the SDL window), so
// there is no loader to write or keep in sync. (Rejected: a loader through
// eglGetProcAddress/SDL_GL_GetProcAddress, which needs one pointer per function and a
// separate table per window system for the same result.)
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
