// The Dear ImGui pieces the operator console's panels are built from: the level colours, a
// fixed panel, the LMI bar, label-value tables that fit a narrow window, and the record of the
// text a frame drew (DrawnText, for --dump-figures). Used by console/panels.cc.
#pragma once

#include <imgui.h>

#include <string>
#include <vector>

#include "console/console_model.h"
#include "console/crane_figures.h"
#include "console/panels.h"

namespace rig::console::widgets {

inline const ImVec4 kGreen(0.20f, 0.75f, 0.25f, 1.0f);
inline const ImVec4 kAmber(0.95f, 0.65f, 0.05f, 1.0f);
inline const ImVec4 kRed(0.90f, 0.12f, 0.10f, 1.0f);
inline const ImVec4 kGrey(0.55f, 0.55f, 0.60f, 1.0f);
inline const ImVec4 kWhite(1.0f, 1.0f, 1.0f, 1.0f);
inline const ImVec4 kReplay(0.45f, 0.25f, 0.75f, 1.0f);  // replay mode: not the live site

// Fixed panels: no moving, resizing, collapsing or saved layout.
inline constexpr ImGuiWindowFlags kPanelFlags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                                         ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoFocusOnAppearing;

ImVec4 ColourOf(Level level);

// A fixed, titled panel at (x, y), w x h pixels; ImGui::End() follows whatever it returns.
bool BeginPanel(const char* title, float x, float y, float w, float h);

// Horizontal bar 0..120 % coloured by the LMI level, with marks at 90 and 100 %. Returns the
// text drawn on it.
std::string LmiBar(const CraneFigures& f, float height);

// One line of the frame's text (DrawnText): "panel | label | text".
void Note(DrawnText* out, const char* panel, const std::string& label, const std::string& text);

// printf into a string, for text that is both drawn and noted.
std::string Format(const char* format, ...) __attribute__((format(printf, 1, 2)));

// "-0.00" -> "0.00": a reading that rounds to zero has no sign.
void DropNegativeZero(char* text);

// One "label  value" cell of a table; `brief` is the label where the panel is narrow (a 640 px
// window), null: the same.
struct Cell {
  std::string label;
  std::string text;
  ImVec4 colour;
  const char* brief = nullptr;
};

Cell Value(std::string label, const char* format, double value, const ImVec4& colour = kWhite,
           const char* brief = nullptr);

// A panel narrower than this shows the brief labels.
constexpr float kNarrowPanelPx = 300.0f;

// Cells as label-value pairs, `pairs` side by side per row; one a line in a narrow panel.
void CellTable(const char* id, const std::vector<Cell>& cells, int pairs, const char* panel, DrawnText* out);

}  // namespace rig::console::widgets
