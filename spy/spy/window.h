// rig-spy-window's window (SDL2 + Dear ImGui): the spy's source and state on the first line; the
// channel table (channel, type, messages, rate, mean / largest size, refusals with their reasons,
// senders; a click selects a row); under it the selected channel's last message as a tree of
// fields (structs and arrays expandable, arrays with their length and first elements, the unit
// each field's name carries, radians also in degrees). When the spy dies its exit and its last
// lines on stderr are shown there and printed on the terminal.
#pragma once

#include "spy/options.h"

namespace rig::spy {

// Opens the window (exit 2 when there is no display: before any child is started), starts the
// spy, runs until the window is closed, *stop becomes true or --duration-s is over (or at once
// when the spy dies and --duration-s is given). The exit code: 0, 1 when the spy died or a file
// could not be written, 2 without a display.
int RunSpyWindow(const Options& options, const volatile int* stop);

}  // namespace rig::spy
