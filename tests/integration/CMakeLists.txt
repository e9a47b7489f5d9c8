# Multi-process integration tests of the whole rig (physics-proc, operator consoles, render-proc,
# lcm-logger) over network namespaces. Shell scripts with shared fixtures in lib.sh (and
# x_display.sh for the windowed ones); each takes the build tree as its argument. They need root
# (ip netns / unshare) and exit 77 = skipped otherwise or where namespaces cannot be made. Every
# script bounds itself with `timeout` (SIGTERM -> its trap stops the processes and deletes the
# namespaces) well inside ctest's TIMEOUT. RUN_SERIAL: the rig keeps wall-clock deadlines (500 ms
# watchdog) and runs the sim 8x faster than real time; sharing the cores with other tests would
# test the machine, not the rig.
function(rig_integration_test name labels)
  add_test(NAME integration_${name}
    COMMAND timeout --kill-after=10 270 bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh ${PROJECT_BINARY_DIR})
  set_tests_properties(integration_${name} PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS "${labels}")
endfunction()
rig_integration_test(networked_lift integration)
rig_integration_test(console_kill_rearm integration)
rig_integration_test(hostile_packets_rig integration)
# The windowed human session under Xvfb: keyboard (xdotool) and the virtual gamepad (below).
rig_integration_test(human_keyboard "integration;human")
rig_integration_test(human_gamepad "integration;human")
# A complete lift flown through both consoles' keyboards: two station hosts, each with its own
# display, the keys pressed by rig-key-pilot (XTEST) from the tailing plan.
find_package(X11)
if(X11_XTest_FOUND)
  add_executable(rig-key-pilot key_pilot.cc)
  target_link_libraries(rig-key-pilot PRIVATE rig_console X11::Xtst X11::X11)
  rig_integration_test(human_keyboard_lift "integration;human;stations")
endif()

# Session authority (signed messages, roster, e-stops, restart, recording failures, two rigs).
add_executable(rig-forge forge.cc)
target_link_libraries(rig-forge PRIVATE rig_transport lcmtypes PkgConfig::SODIUM)
rig_integration_test(authority_impostors "integration;authority")
rig_integration_test(authority_estop "integration;authority")
rig_integration_test(authority_restart "integration;authority")
rig_integration_test(authority_full_disk "integration;authority")
rig_integration_test(authority_two_rigs "integration;authority;evidence")
rig_integration_test(authority_tandem "integration;authority")

# The instructor's faults over LCM: taken, refused, cleared, acting in the physics, unseen by trainees.
rig_integration_test(instructor_faults "integration;instructor")
# Snapshot, pause, backtrack over LCM: the journal, the epoch, the same states from the same inputs.
rig_integration_test(instructor_session "integration;instructor;evidence")
# Station faults (latency, link loss, LMI sensor, stuck control) against numbers, a scripted console.
rig_integration_test(instructor_station_faults "integration;instructor")
# A lesson script on the four-host LAN, the instructor on its own host; the session re-run exactly.
rig_integration_test(instructor_lesson "integration;instructor;evidence")
# The instructor's window under Xvfb: buttons clicked with xdotool, the screenshot checked.
rig_integration_test(instructor_window "integration;instructor")
# The whole rig windowed under Xvfb (scripted consoles, the instructor station): it completes.
rig_integration_test(stations_windowed_rig "integration;stations")
# rig_spy.py (the channel spy) against LCM's own generated decoders, from a log and live.
rig_integration_test(evidence_spy "integration;evidence")
rig_integration_test(evidence_spy_window "integration;evidence")  # rig-spy-window (spy/) under Xvfb on a log
# The debrief report of a recorded session: its numbers against the log, a headless browser's view,
# damaged and truncated logs.
rig_integration_test(evidence_debrief "integration;evidence")
# rig-replay: its controls against the log's own timestamps, a replayed render-proc against a live one.
rig_integration_test(evidence_replay "integration;evidence")
# The launcher's verdicts: a config typo, a failing child, two sessions at once.
rig_integration_test(stations_launcher "integration;stations")
# The console's erection information window against the world state it was drawn from: a known,
# changing lift from rig-figures-feed (signed as physics), the console under Xvfb writing its
# screenshot and the text of the same frame (--dump-figures), both checked against the log.
add_executable(rig-figures-feed figures_feed.cc)
target_link_libraries(rig-figures-feed PRIVATE rig_transport lcmtypes)
add_test(NAME integration_console_figures
  COMMAND timeout --kill-after=10 60 bash ${CMAKE_CURRENT_SOURCE_DIR}/console_figures.sh ${PROJECT_BINARY_DIR})
set_tests_properties(integration_console_figures PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 90 RUN_SERIAL TRUE LABELS "integration;stations")
# launcher_summary.json is rounded for people like the other summaries (tools/rig_launcher.py).
add_test(NAME launcher_summary_rounding
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/launcher_summary_rounding.py ${PROJECT_SOURCE_DIR})
set_tests_properties(launcher_summary_rounding PROPERTIES TIMEOUT 30 LABELS stations)
