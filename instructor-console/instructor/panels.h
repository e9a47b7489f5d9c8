// The instructor window's Dear ImGui panels, drawn from a SessionView and the form state alone
// (no SDL, no GL): a banner (session, sim time, run state, epoch, pace, assessment); the site
// overview (top view: steel footprint, foundation, saddles, both cranes with their working and
// largest radii, booms, hooks, the load); both cranes' erection figures side by side and the
// load's; the load's tilt over time; the controls (session, snapshots and backtrack, faults with
// physics' fault status); the event timeline. Buttons do not send anything themselves: they
// return the action's words, which go through the same parser as the command line and lessons.
// Call between ImGui::NewFrame and ImGui::Render.
#pragma once

#include <string>
#include <vector>

#include "instructor/session_view.h"

namespace rig::instructor {

// The fault form and the other inputs of the controls panel (kept between frames).
struct ControlsState {
  int fault_kind = 0;    // index into the form's fault list
  int fault_crane = 0;   // 0 main, 1 tail
  // Per fault kind (the form's order: wind, slip, slew brake, LMI sensor, link, latency, stuck,
  // stall, settlement), up to three magnitudes in display units (see panels.cc).
  float values[9][3] = {{12.0f, 270.0f, 0.0f}, {0.05f}, {0.0f}, {0.0f}, {0.0f}, {0.3f}, {3.0f, -0.5f}, {0.0f}, {1.0f, 20.0f}};
  float in_s = 0.0f, duration_s = 30.0f;
  float time_scale = 1.0f;
  char snapshot_label[49] = "";
  int backtrack_choice = -1;   // snapshot number, -1 = latest, 0 = the session's start
  bool timeline_instructor = true;  // show instructor reports in the timeline
};

// What the window knows of its link to physics.
struct LinkView {
  std::string station;  // the instructor's roster id
  bool sending = false;  // an action is waiting for physics' confirmation
  std::string last;      // how the last action went ("pause: done", "fault wind: refused: ...")
};

// Draws every panel; returns the words of the action the instructor asked for this frame (empty
// if none).
std::vector<std::string> DrawInstructorPanels(const SessionView& view, const LinkView& link, ControlsState* form,
                                              float width_px, float height_px);

// The fault form as action words (fault KIND --crane C --option value ... --in S --duration S),
// for the form state `form` (exposed for tests).
std::vector<std::string> FaultWords(const ControlsState& form);

}  // namespace rig::instructor
