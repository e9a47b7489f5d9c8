#include "console/panel_widgets.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <utility>

namespace rig::console::widgets {
ImVec4 ColourOf(Level level) {
  switch (level) {
    case Level::kOk:
      return kGreen;
    case Level::kInfo:
      return kGrey;
    case Level::kWarning:
      return kAmber;
    case Level::kDanger:
      return kRed;
  }
  return kGrey;
}

bool BeginPanel(const char* title, float x, float y, float w, float h) {
  ImGui::SetNextWindowPos(ImVec2(x, y));
  ImGui::SetNextWindowSize(ImVec2(w, h));
  return ImGui::Begin(title, nullptr, kPanelFlags);
}

// Horizontal bar 0..120 % coloured by the LMI level, with marks at 90 and 100 %. Returns the
// text drawn on it.
std::string LmiBar(const CraneFigures& f, float height) {
  const float fraction = static_cast<float>(std::clamp(f.capacity_pct / 120.0, 0.0, 1.0));
  char overlay[48];
  if (f.lmi_rated) {
    std::snprintf(overlay, sizeof overlay, "%.1f %% of %.1f t", f.capacity_pct, f.rated_capacity_t);
  } else {
    std::snprintf(overlay, sizeof overlay, "NOT RATED at this radius");
  }
  ImGui::PushStyleColor(ImGuiCol_PlotHistogram, ColourOf(f.lmi_level));
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float width = ImGui::GetContentRegionAvail().x;
  ImGui::ProgressBar(fraction, ImVec2(width, height), overlay);
  ImGui::PopStyleColor();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (double mark : {90.0, 100.0}) {
    const float x = origin.x + width * static_cast<float>(mark / 120.0);
    draw->AddLine(ImVec2(x, origin.y), ImVec2(x, origin.y + height), ImGui::GetColorU32(mark < 100.0 ? kAmber : kRed),
                  2.0f);
  }
  return overlay;
}

// One line of the frame's text (DrawnText): "panel | label | text", a line break drawn inside
// the text written as the two characters \n.
void Note(DrawnText* out, const char* panel, const std::string& label, const std::string& text) {
  if (out == nullptr) return;
  std::string line = std::string(panel) + " | " + label + " | ";
  for (char c : text) {
    if (c == '\n') {
      line += "\\n";
    } else {
      line += c;
    }
  }
  out->push_back(line);
}

// printf into a string, for text that is both drawn and noted.
std::string Format(const char* format, ...) {
  char text[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  return text;
}

// "-0.00" -> "0.00": a reading that rounds to zero has no sign.
void DropNegativeZero(char* text) {
  if (text[0] != '-') return;
  for (const char* c = text + 1; *c != '\0' && *c != ' '; ++c) {
    if (*c >= '1' && *c <= '9') return;
  }
  for (char* c = text; *c != '\0'; ++c) c[0] = c[1];
}


Cell Value(std::string label, const char* format, double value, const ImVec4& colour, const char* brief) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  DropNegativeZero(text);
  return {std::move(label), text, colour, brief};
}


// Cells as label-value pairs, `pairs` side by side per row. The label columns are as wide as
// their longest label (labels are never cut); values wrap in what is left. Where the labels
// would take more than half the width (a narrow panel), one cell a line instead: the label, and
// its value beside it if it fits, else on the next line.
void CellTable(const char* id, const std::vector<Cell>& cells, int pairs, const char* panel, DrawnText* out) {
  pairs = std::max(1, pairs);
  const float per_pair = ImGui::GetContentRegionAvail().x / static_cast<float>(pairs);
  const bool narrow = per_pair < kNarrowPanelPx;
  auto label = [narrow](const Cell& c) { return narrow && c.brief != nullptr ? c.brief : c.label.c_str(); };
  for (const Cell& c : cells) Note(out, panel, label(c), c.text);
  float widest[2] = {0.0f, 0.0f};
  for (size_t i = 0; i < cells.size(); ++i) {
    float& w = widest[std::min<size_t>(i % static_cast<size_t>(pairs), 1)];
    w = std::max(w, ImGui::CalcTextSize(label(cells[i])).x);
  }
  if (pairs == 1 && widest[0] > 0.5f * per_pair) {
    const float gap = ImGui::CalcTextSize("  ").x;
    for (const Cell& c : cells) {
      const float need = ImGui::CalcTextSize(label(c)).x + gap + ImGui::CalcTextSize(c.text.c_str()).x;
      ImGui::TextUnformatted(label(c));
      if (need <= per_pair) {
        ImGui::SameLine(0.0f, gap);
      } else {
        ImGui::Indent();
      }
      ImGui::PushStyleColor(ImGuiCol_Text, c.colour);
      ImGui::TextWrapped("%s", c.text.c_str());
      ImGui::PopStyleColor();
      if (need > per_pair) ImGui::Unindent();
    }
    return;
  }
  if (!ImGui::BeginTable(id, 2 * pairs, ImGuiTableFlags_SizingStretchProp)) return;
  for (int pair = 0; pair < pairs; ++pair) {
    ImGui::TableSetupColumn("label", ImGuiTableColumnFlags_WidthFixed, widest[std::min(pair, 1)]);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 1.0f);
  }
  for (size_t i = 0; i < cells.size(); ++i) {
    const int pair = static_cast<int>(i % static_cast<size_t>(pairs));
    if (pair == 0) ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(2 * pair);
    ImGui::TextUnformatted(label(cells[i]));
    ImGui::TableSetColumnIndex(2 * pair + 1);
    ImGui::PushStyleColor(ImGuiCol_Text, cells[i].colour);
    ImGui::TextWrapped("%s", cells[i].text.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::EndTable();
}

}  // namespace rig::console::widgets
