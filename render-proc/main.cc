// render-proc: the rig's 3D view of the site, drawn from scene_description and world_state
// alone. Flags: see render/options.h or --help.
#include <malloc.h>

#include <cstdio>
#include <string>

#include "render/app.h"
#include "render/options.h"

int main(int argc, char** argv) {
  // glibc returns freed heap to the kernel eagerly (trim) and grows it in small steps; Mesa's
  // llvmpipe allocates and frees large scene bins every frame, and the resulting mmap/munmap
  // and page faults cost a large share of the frame. Keep 512 MiB around instead.
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
  mallopt(M_MMAP_THRESHOLD, 64 * 1024 * 1024);

  rig::render::Options options;
  std::string error;
  if (!rig::render::ParseOptions(argc, argv, &options, &error)) {
    std::fprintf(stderr, "render-proc: %s\n%s", error.c_str(), rig::render::UsageText());
    return 64;  // EX_USAGE
  }
  if (options.help) {
    std::printf("%s", rig::render::UsageText());
    return 0;
  }
  return rig::render::RunRenderProc(options);
}
