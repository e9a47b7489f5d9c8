// render-proc's modes (live window or headless, log replay, screenshot, benchmark) on top of
// the rig_render library. main.cc only parses flags and calls RunRenderProc.
#pragma once

#include "render/options.h"

namespace rig::render {

// Runs until the window closes, the replay ends (headless), the screenshot is written or the
// benchmark is done. Returns the process exit code: 0 success, 1 setup failure (context, log,
// LCM), 2 the requested sim time or scene never arrived within --timeout-s.
int RunRenderProc(const Options& options);

}  // namespace rig::render
