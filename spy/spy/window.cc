#include "spy/window.h"

#include <SDL2/SDL.h>
#include <imgui.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "console/imgui_sdl_window.h"
#include "spy/spy_process.h"
#include "spy/stream_table.h"
#include "spy/units.h"

namespace rig::spy {
namespace {

using Json = nlohmann::ordered_json;

constexpr size_t kPreviewElements = 8;  // numbers of an array shown on its own row
constexpr size_t kElementsListed = 64;  // elements of an open array listed (then "... N more")
constexpr int kTableRowsShown = 10;     // channel rows before the table scrolls
constexpr int kFramePeriod_ms = 16;
constexpr float kFieldColumn_px = 320.0f, kValueColumn_px = 440.0f;

const ImVec4 kRed(0.97f, 0.38f, 0.32f, 1.0f);
const ImVec4 kAmber(0.96f, 0.72f, 0.26f, 1.0f);
const ImVec4 kGreen(0.45f, 0.85f, 0.45f, 1.0f);
const ImVec4 kDim(0.62f, 0.64f, 0.68f, 1.0f);

double NowS() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

// Printable ASCII for the window (the default font has no other glyphs; control bytes never).
std::string Printable(const std::string& text) {
  std::string out;
  for (unsigned char c : text) out += (c >= ' ' && c <= '~') ? static_cast<char>(c) : '?';
  return out;
}

std::string Scalar(const Json& v, int digits) {
  char text[64];
  if (v.is_number_unsigned()) return std::to_string(v.get<uint64_t>());
  if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
  if (v.is_number_float()) {
    // `digits` significant digits, in fixed notation where that stays short (1291860 N, not
    // 1.29186e+06), trailing zeros dropped.
    const double x = v.get<double>();
    const double magnitude = std::fabs(x);
    if (magnitude < 1e-4 || magnitude >= 1e9) {
      std::snprintf(text, sizeof(text), "%.*g", digits, x);
      return text;
    }
    const int decimals = std::max(0, digits - 1 - static_cast<int>(std::floor(std::log10(magnitude))));
    std::snprintf(text, sizeof(text), "%.*f", decimals, x);
    std::string out = text;
    if (out.find('.') != std::string::npos) {
      out.erase(out.find_last_not_of('0') + 1);
      if (out.back() == '.') out.pop_back();
    }
    return out == "-0" ? "0" : out;
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return Printable(v.get<std::string>());
  if (v.is_null()) return "null";
  return Printable(v.dump());
}

bool IsContainer(const Json& v) { return v.is_object() || v.is_array(); }

// An array's own row: its first numbers, or what its elements are.
std::string ArraySummary(const Json& a) {
  if (a.empty()) return "[] (empty)";
  if (IsContainer(a[0])) {
    return std::to_string(a.size()) + (a[0].is_object() ? (a.size() == 1 ? " struct" : " structs") : " arrays");
  }
  std::string out = "[";
  for (size_t i = 0; i < std::min(a.size(), kPreviewElements); ++i) out += (i ? ", " : "") + Scalar(a[i], 4);
  return out + (a.size() > kPreviewElements ? ", ... ]  (" + std::to_string(a.size()) + " in all)" : "]");
}

// The unit column: the unit the field's name carries, and the value as a person reads it.
void UnitCell(const std::string& field, const Json* scalar) {
  const bool envelope = !field.empty() && field[0] == '_';
  std::string unit = envelope ? "envelope (signed by)" : UnitOf(field);
  if (envelope && field == "_session") unit = "envelope (session)";
  if (scalar != nullptr && scalar->is_number()) {
    const std::string also = AlsoAs(field, scalar->get<double>());
    if (!also.empty()) unit += "  " + also;
  }
  if (!unit.empty()) ImGui::TextColored(kDim, "%s", unit.c_str());
}

// One field and, when open, what it holds. `field`: the name whose unit applies (array elements
// take their array's).
void FieldRows(const std::string& label, const std::string& field, const Json& v, int depth, int open_depth) {
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  const ImGuiTreeNodeFlags flags = ImGuiTreeNodeFlags_SpanFullWidth;
  const bool envelope = !field.empty() && field[0] == '_';
  if (v.is_object() || (v.is_array() && !v.empty())) {
    if (depth < open_depth) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    const bool open = v.is_array() ? ImGui::TreeNodeEx(label.c_str(), flags, "%s [%zu]", label.c_str(), v.size())
                                   : ImGui::TreeNodeEx(label.c_str(), flags, "%s", label.c_str());
    ImGui::TableNextColumn();
    if (v.is_array()) {
      ImGui::TextUnformatted(ArraySummary(v).c_str());
    } else {
      ImGui::TextColored(kDim, "{%zu fields}", v.size());
    }
    ImGui::TableNextColumn();
    UnitCell(field, nullptr);
    if (!open) return;
    if (v.is_object()) {
      for (const auto& [key, value] : v.items()) FieldRows(key, key, value, depth + 1, open_depth);
    } else {
      const size_t listed = std::min(v.size(), kElementsListed);
      for (size_t i = 0; i < listed; ++i) FieldRows("[" + std::to_string(i) + "]", field, v[i], depth + 1, open_depth);
      if (v.size() > listed) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextColored(kDim, "    ... %zu more, not listed", v.size() - listed);
      }
    }
    ImGui::TreePop();
    return;
  }
  ImGui::TreeNodeEx(label.c_str(),
                    flags | ImGuiTreeNodeFlags_Leaf | ImGuiTreeNodeFlags_NoTreePushOnOpen | ImGuiTreeNodeFlags_Bullet,
                    "%s", label.c_str());
  ImGui::TableNextColumn();
  const std::string text = v.is_array() ? ArraySummary(v) : Scalar(v, 6);
  if (envelope) {
    ImGui::TextColored(kDim, "%s", text.c_str());
  } else {
    ImGui::TextUnformatted(text.c_str());
  }
  if (ImGui::IsItemHovered() && v.is_string() && text.size() > 60) ImGui::SetTooltip("%s", text.c_str());
  ImGui::TableNextColumn();
  UnitCell(field, &v);
}

struct View {
  StreamTable table;
  bool have_table = false;
  int64_t lines = 0, bad_lines = 0;
  std::string bad_line_error;
  double last_line_s = -1.0;  // monotonic
  std::string selected;
  bool spy_ended = false, spy_dead = false;
  std::string ending;  // how the spy ended, one line
};

std::string Join(const std::vector<std::pair<std::string, int64_t>>& counts) {
  std::string out;
  for (const auto& [name, n] : counts) out += (out.empty() ? "" : ", ") + Printable(name) + " " + std::to_string(n);
  return out;
}

void StatusLines(const View& view, const SpyProcess& spy, const Options& options) {
  const StreamTable& t = view.table;
  if (view.spy_dead) {
    ImGui::TextColored(kRed, "spy: %s", view.ending.c_str());
  } else if (view.spy_ended) {
    ImGui::TextColored(kAmber, "spy: %s", view.ending.c_str());
  } else {
    ImGui::TextColored(kGreen, "spy: running (pid %d)", static_cast<int>(spy.pid()));
  }
  ImGui::SameLine(0, 24);
  if (view.lines > 0) {
    ImGui::Text("line %lld, %.1f s ago%s", static_cast<long long>(t.stream_line), NowS() - view.last_line_s,
                t.final ? " (its last)" : "");
  } else if (!view.spy_ended) {
    ImGui::TextColored(kDim, "waiting for its first line");
  }
  ImGui::SameLine(0, 24);
  const std::string source = view.have_table ? t.source : (options.live ? "live" : "log " + options.log_file);
  ImGui::TextUnformatted(Printable(source).c_str());
  if (!t.error.empty()) ImGui::TextColored(kRed, "the log cannot be read further: %s", Printable(t.error).c_str());
  if (t.fragments > 0) {
    ImGui::TextColored(kAmber, "%lld fragmented datagrams seen (large messages; not reassembled live)",
                       static_cast<long long>(t.fragments));
  }
  if (view.bad_lines > 0) {
    ImGui::TextColored(kAmber, "%lld lines from the spy not readable: %s", static_cast<long long>(view.bad_lines),
                       view.bad_line_error.c_str());
  }
  if (spy.dropped_lines() > 0) {
    ImGui::TextColored(kAmber, "%zu lines from the spy longer than %zu MB dropped", spy.dropped_lines(),
                       SpyProcess::kMaxLineBytes >> 20);
  }
}

// How the spy died, wrapped to the window, in a red frame (drawn around the group afterwards:
// ImGui 1.86's child windows cannot size themselves to wrapped text).
void DeathPanel(const View& view, const SpyProcess& spy, const Options& options) {
  ImGui::Spacing();
  ImGui::Indent(8.0f);
  ImGui::BeginGroup();
  ImGui::PushTextWrapPos(ImGui::GetContentRegionMax().x - 8.0f);
  ImGui::PushStyleColor(ImGuiCol_Text, kRed);
  ImGui::TextWrapped("The spy %s.", view.ending.c_str());
  ImGui::PopStyleColor();
  ImGui::TextColored(kDim, "it was:");
  ImGui::Indent(24.0f);
  ImGui::TextWrapped("%s --stream", TerminalCommand(options).c_str());
  ImGui::Unindent(24.0f);
  if (spy.stderr_tail().empty()) {
    ImGui::TextColored(kDim, "nothing on its stderr");
  } else {
    ImGui::TextColored(kDim, "its last lines on stderr:");
    ImGui::Indent(24.0f);
    for (const std::string& line : spy.stderr_tail()) ImGui::TextWrapped("%s", line.c_str());
    ImGui::Unindent(24.0f);
  }
  ImGui::TextColored(kDim, "Close the window to exit (status 1). The terminal view: tools/rig_spy.py, same arguments.");
  ImGui::PopTextWrapPos();
  ImGui::EndGroup();
  ImGui::Unindent(8.0f);
  const ImVec2 low = ImGui::GetItemRectMin(), high = ImGui::GetItemRectMax();
  ImGui::GetWindowDrawList()->AddRect(
      ImVec2(low.x - 6.0f, low.y - 4.0f),
      ImVec2(ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x, high.y + 4.0f), ImGui::GetColorU32(kRed),
      3.0f);
  ImGui::Spacing();
  ImGui::Spacing();
}

void ChannelTable(View* view) {
  const StreamTable& t = view->table;
  if (t.channels.empty()) {
    ImGui::TextColored(kDim, view->have_table ? "no messages yet" : "");
    return;
  }
  const float row_px = ImGui::GetTextLineHeight() + 2.0f * ImGui::GetStyle().CellPadding.y;
  const int rows = std::min(static_cast<int>(t.channels.size()), kTableRowsShown) + 1;
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("channels", 7, flags, ImVec2(0, rows * row_px + 4.0f))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("channel", ImGuiTableColumnFlags_WidthFixed, 150.0f);
  ImGui::TableSetupColumn("type", ImGuiTableColumnFlags_WidthFixed, 180.0f);
  ImGui::TableSetupColumn("messages", ImGuiTableColumnFlags_WidthFixed, 65.0f);
  ImGui::TableSetupColumn("rate Hz", ImGuiTableColumnFlags_WidthFixed, 55.0f);
  ImGui::TableSetupColumn("mean / max B", ImGuiTableColumnFlags_WidthFixed, 95.0f);
  ImGui::TableSetupColumn("refused (why)", ImGuiTableColumnFlags_WidthFixed, 290.0f);
  ImGui::TableSetupColumn("senders", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableHeadersRow();
  for (const ChannelRow& c : t.channels) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    const std::string name = Printable(c.channel);
    if (ImGui::Selectable(name.c_str(), view->selected == c.channel, ImGuiSelectableFlags_SpanAllColumns)) {
      view->selected = c.channel;
    }
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(Printable(c.type).c_str());
    ImGui::TableNextColumn();
    ImGui::Text("%lld", static_cast<long long>(c.messages));
    ImGui::TableNextColumn();
    if (c.rate_hz >= 0.0) {
      ImGui::Text("%.1f", c.rate_hz);
    } else {
      ImGui::TextColored(kDim, "-");
    }
    ImGui::TableNextColumn();
    ImGui::Text("%.0f / %lld", c.mean_bytes, static_cast<long long>(c.largest_bytes));
    ImGui::TableNextColumn();
    if (c.refused == 0) {
      ImGui::TextColored(kDim, "0");
    } else {
      const std::string why = Join(c.refused_reasons);
      ImGui::TextColored(kAmber, "%lld%s%s", static_cast<long long>(c.refused), why.empty() ? "" : ": ", why.c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("refused: %s", why.c_str());
    }
    ImGui::TableNextColumn();
    const std::string senders = Join(c.senders);
    ImGui::TextUnformatted(senders.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", senders.c_str());
  }
  ImGui::EndTable();
}

void MessageTree(const View& view, const Options& options) {
  const ChannelRow* c = view.table.Find(view.selected);
  if (c == nullptr) return;
  ImGui::Text("last message on %s (%s)", Printable(c->channel).c_str(), Printable(c->type).c_str());
  if (c->last.is_null()) {
    ImGui::SameLine();
    ImGui::TextColored(kDim, ": none valid (%lld refused)", static_cast<long long>(c->refused));
    return;
  }
  ImGui::SameLine();
  ImGui::TextColored(kDim, "  of %lld; structs and arrays open with a click", static_cast<long long>(c->messages));
  const ImGuiTableFlags flags = ImGuiTableFlags_BordersV | ImGuiTableFlags_BordersOuterH | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_Resizable | ImGuiTableFlags_ScrollY | ImGuiTableFlags_NoBordersInBody;
  if (!ImGui::BeginTable("fields", 3, flags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("field", ImGuiTableColumnFlags_WidthFixed, kFieldColumn_px);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthFixed, kValueColumn_px);
  ImGui::TableSetupColumn("unit", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableHeadersRow();
  ImGui::PushID(c->channel.c_str());
  for (const auto& [key, value] : c->last.items()) FieldRows(key, key, value, 0, options.open_depth);
  ImGui::PopID();
  ImGui::EndTable();
}

// The channel shown first: --select, else world_state, else the first with a message.
void DefaultSelection(View* view, const Options& options) {
  if (!view->selected.empty() || view->table.channels.empty()) return;
  for (const std::string& want : {options.select_channel, std::string("world_state")}) {
    if (!want.empty() && view->table.Find(want) != nullptr) {
      view->selected = want;
      return;
    }
  }
  view->selected = view->table.channels.front().channel;
  for (const ChannelRow& c : view->table.channels) {
    if (!c.last.is_null()) {
      view->selected = c.channel;
      return;
    }
  }
}

// New lines from the spy: copied, counted, the newest parsed (older ones of the same frame are
// superseded by it: the spy writes the whole table each time).
void TakeLines(const std::vector<std::string>& lines, std::FILE* copy, View* view) {
  for (const std::string& line : lines) {
    if (copy != nullptr) {
      std::fwrite(line.data(), 1, line.size(), copy);
      std::fputc('\n', copy);
    }
  }
  if (copy != nullptr && !lines.empty()) std::fflush(copy);
  if (lines.empty()) return;
  view->lines += static_cast<int64_t>(lines.size());
  view->last_line_s = NowS();
  std::string error;
  if (ParseStreamLine(lines.back(), &view->table, &error)) {
    view->have_table = true;
  } else {
    ++view->bad_lines;
    view->bad_line_error = Printable(error.substr(0, 200));
  }
}

// Once the spy has ended: how, in the window and on the terminal.
void NoteEnding(const SpyProcess& spy, const Options& options, View* view) {
  view->spy_ended = true;
  view->spy_dead = !spy.exited_cleanly() || view->lines == 0;
  view->ending = spy.ExitText();
  if (view->lines == 0 && view->ending != "could not start") {
    view->ending += " before its first line";
  } else if (view->lines > 0) {
    view->ending += " after " + std::to_string(view->lines) + " line" + (view->lines == 1 ? "" : "s");
  }
  if (!view->spy_dead) {
    std::fprintf(stderr, "rig-spy-window: the spy %s; the window shows its last\n", view->ending.c_str());
    return;
  }
  std::fprintf(stderr, "rig-spy-window: the spy %s: %s --stream\n", view->ending.c_str(),
               TerminalCommand(options).c_str());
  if (spy.stderr_tail().empty()) {
    std::fprintf(stderr, "rig-spy-window: (nothing on its stderr)\n");
  } else {
    std::fprintf(stderr, "rig-spy-window: its last lines on stderr:\n");
    for (const std::string& line : spy.stderr_tail()) std::fprintf(stderr, "rig-spy-window: | %s\n", line.c_str());
  }
}

bool WriteScreenshot(console::ImGuiSdlWindow* s, int width, int height, const std::string& file) {
  std::vector<uint8_t> rgb;
  s->gl.ReadRgb(width, height, &rgb);
  if (stbi_write_png(file.c_str(), width, height, 3, rgb.data(), width * 3) == 0) {
    std::fprintf(stderr, "rig-spy-window: cannot write the screenshot %s\n", file.c_str());
    return false;
  }
  return true;
}

// Where SDL could draw at all: the instructor console's test (instructor-console/main.cc).
bool HaveDisplay() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER"}) {
    const char* v = std::getenv(name);
    if (v != nullptr && *v != '\0') return true;
  }
  return false;
}

// SDL falls back to its offscreen (EGL) or dummy driver when no X or Wayland server answers
// (DISPLAY set, server gone): a window nobody sees, unless SDL_VIDEODRIVER asked for it.
bool InvisibleDriver() {
  const char* driver = SDL_GetCurrentVideoDriver();
  const char* asked = std::getenv("SDL_VIDEODRIVER");
  if (driver == nullptr) return true;
  const std::string d = driver;
  return (d == "offscreen" || d == "dummy") && (asked == nullptr || d != asked);
}

}  // namespace

int RunSpyWindow(const Options& options, const volatile int* stop) {
  console::ImGuiSdlWindow s;
  std::string error;
  if (!HaveDisplay()) {
    error = "DISPLAY, WAYLAND_DISPLAY and SDL_VIDEODRIVER are unset";
  } else if (!s.Open(options.title, options.window_x, options.window_y, options.width, options.height, &error)) {
    error = "SDL: " + error;
  } else if (InvisibleDriver()) {
    error = std::string("SDL found only its '") + SDL_GetCurrentVideoDriver() + "' video driver";
  }
  if (!error.empty()) {
    std::fprintf(stderr,
                 "rig-spy-window: no display to open a window on (%s). The same spy in a terminal:\n"
                 "  %s\n",
                 error.c_str(), TerminalCommand(options).c_str());
    return 2;
  }
  std::FILE* copy = nullptr;
  if (!options.stream_copy_file.empty()) {
    copy = std::fopen(options.stream_copy_file.c_str(), "w");
    if (copy == nullptr) {
      std::fprintf(stderr, "rig-spy-window: cannot write %s\n", options.stream_copy_file.c_str());
      return 1;
    }
  }
  SpyProcess spy;
  const std::vector<std::string> command = SpyCommand(options);
  if (spy.Start(command, &error)) {
    std::fprintf(stderr, "rig-spy-window: the spy (pid %d): %s --stream\n", static_cast<int>(spy.pid()),
                 TerminalCommand(options).c_str());
  }
  View view;
  int exit_code = 0;
  const double start_s = NowS();
  int width = 0, height = 0;
  bool running = true;
  std::vector<std::string> lines;
  while (running) {
    const bool closed = s.PollEvents();
    lines.clear();
    spy.Poll(&lines);
    TakeLines(lines, copy, &view);
    DefaultSelection(&view, options);
    if (!view.spy_ended && spy.finished()) NoteEnding(spy, options, &view);
    running = !closed && *stop == 0 && (options.duration_s <= 0.0 || NowS() - start_s < options.duration_s) &&
              !(view.spy_dead && options.duration_s > 0.0);  // a script's bound: the dead spy's frame, then out
    s.NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImGui::GetIO().DisplaySize);
    ImGui::Begin("spy", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
    StatusLines(view, spy, options);
    if (view.spy_dead) DeathPanel(view, spy, options);
    ImGui::Spacing();
    ChannelTable(&view);
    ImGui::Spacing();
    MessageTree(view, options);
    ImGui::End();
    s.Render(&width, &height);
    if (!running && !options.screenshot_file.empty() && !WriteScreenshot(&s, width, height, options.screenshot_file)) {
      exit_code = 1;
    }
    SDL_GL_SwapWindow(s.window);
    if (running) std::this_thread::sleep_for(std::chrono::milliseconds(kFramePeriod_ms));
  }
  spy.Stop();
  if (copy != nullptr) std::fclose(copy);
  std::fprintf(stderr, "rig-spy-window: %lld lines from the spy (%lld not readable), the last with %zu channels\n",
               static_cast<long long>(view.lines), static_cast<long long>(view.bad_lines), view.table.channels.size());
  return view.spy_dead ? 1 : exit_code;
}

}  // namespace rig::spy
