#!/usr/bin/env bash
# Installs every Debian 12 package the rig needs to build, test and run. Idempotent.
# Run as root (or with sudo available).
set -euo pipefail
SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
PKGS=(
  build-essential cmake pkg-config git
  libode-dev            # rigid-body dynamics of the suspension model
  liblcm-dev liblcm-bin # LCM transport, lcm-gen, lcm-logger and lcm-logplayer
  libsodium-dev         # Ed25519 signatures of every rig message (libsodium23 for the Python tools)
  libeigen3-dev         # kinematics linear algebra
  libyaml-cpp-dev       # scenario / plan / mapping configs
  nlohmann-json3-dev    # summary JSON output
  libsdl2-dev           # windows and gamepad input
  libimgui-dev          # console panels (SDL2 + OpenGL3 backends)
  libstb-dev            # PNG output of screenshots
  libgl-dev libegl-dev libgl1-mesa-dri libegl-mesa0 # OpenGL / EGL (Mesa llvmpipe)
  xvfb xauth            # virtual display for headless runs and the windowed tests
  libxtst-dev           # latency_probe and rig-key-pilot press keys in a console window (XTEST)
  xdotool x11-utils     # the windowed tests type into the consoles (XTEST) and find windows;
                        # xdpyinfo tells the launcher the screen size for tiling
  imagemagick           # `import`: screenshots of windows as the X server shows them (tests)
  libgtest-dev libgmock-dev googletest libbenchmark-dev # tests and benchmarks
  iproute2 util-linux   # private network namespaces for LCM traffic
  python3               # launcher and report scripts
  python3-matplotlib    # the debrief's plots (tools/rig_debrief.py)
  python3-yaml          # the debrief's statics curve reads the scenario (tools/rig_statics.py)
  chromium              # headless browser: the debrief test looks at its HTML page as people will
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})) && [[ -n $SUDO ]] && ! command -v sudo >/dev/null; then
  echo "install_deps: these Debian packages are missing: ${missing[*]}" >&2
  echo "install_deps: installing them needs root; run 'bash tools/install_deps.sh' as root once" >&2
  exit 1
fi
if ((${#missing[@]})); then
  echo "install_deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install_deps: all packages present"
fi
