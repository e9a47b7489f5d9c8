#include "replay/commands.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace rig::replay {

const char* const kCommandHelp =
    "commands: play | pause | p (toggle) | speed X (0.1-10) | seek SIM_S | goto SESSION_S | step (one message) |\n"
    "          next (one world state) | loop A B (sim s) | loop off | channels all|NAME[,NAME] | markers |\n"
    "          status | help | quit";

namespace {

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

// A finite number, or false.
bool Number(const std::string& text, double* value) {
  char* end = nullptr;
  *value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0' && std::isfinite(*value);
}

CommandResult Refuse(const std::string& why) { return {why, false, false}; }

std::string Format(const char* fmt, double a, double b = 0.0) {
  char text[160];
  std::snprintf(text, sizeof(text), fmt, a, b);
  return text;
}

CommandResult Loop(const std::vector<std::string>& w, Player* player) {
  if (w.size() == 2 && w[1] == "off") {
    player->ClearLoop();
    return {"loop off"};
  }
  double a = 0, b = 0;
  if (w.size() != 3 || !Number(w[1], &a) || !Number(w[2], &b)) return Refuse("usage: loop A B (sim s) | loop off");
  std::string error;
  if (!player->SetLoopSim(a, b, &error)) return Refuse("loop refused: " + error);
  return {Format("looping sim %.2f s to %.2f s", a, b)};
}

CommandResult Channels(const std::vector<std::string>& w, Player* player) {
  if (w.size() != 2) return Refuse("usage: channels all | NAME[,NAME...]");
  std::vector<std::string> names;
  if (w[1] != "all") {
    std::stringstream in(w[1]);
    for (std::string name; std::getline(in, name, ',');) {
      if (!name.empty()) names.push_back(name);
    }
  }
  player->set_channels(names);
  return {names.empty() ? "every channel" : "channels " + w[1]};
}

}  // namespace

CommandResult RunCommand(const std::string& line, Player* player, int64_t wall_us, const Sink& sink) {
  const std::vector<std::string> w = Words(line);
  if (w.empty()) return {};
  const std::string& c = w[0];
  double x = 0.0;
  if (c == "p") return RunCommand(player->playhead().playing() ? "pause" : "play", player, wall_us, sink);
  if (c == "play" && w.size() == 1) {
    player->Play(wall_us);
    return {"playing"};
  }
  if (c == "pause" && w.size() == 1) {
    player->Pause(wall_us);
    return {"paused"};
  }
  if (c == "speed") {
    if (w.size() != 2 || !Number(w[1], &x) || !player->SetSpeed(x, wall_us)) {
      return Refuse("usage: speed X, X from 0.1 to 10 (sim as recorded = 1)");
    }
    return {Format("speed %.2fx", x)};
  }
  if (c == "seek" || c == "goto") {
    if (w.size() != 2 || !Number(w[1], &x)) return Refuse("usage: " + c + (c == "seek" ? " SIM_S" : " SESSION_S"));
    const char* loop_note = "; outside the loop: loop off";
    if (c == "goto") {
      player->SeekLog(player->index().first_log_us + std::llround(x * 1e6), wall_us, sink);
      return {Format("at session %.2f s (sim %.2f s)", x, player->sim_s(wall_us)) +
              (player->left_loop() ? loop_note : "")};
    }
    std::string error;
    if (!player->SeekSim(x, wall_us, sink, &error)) return Refuse("seek refused: " + error);
    return {Format("at sim %.3f s", player->sim_s(wall_us)) + (player->left_loop() ? loop_note : "")};
  }
  if ((c == "step" || c == "next") && w.size() == 1) {
    const bool ok = c == "step" ? player->StepMessage(wall_us, sink) : player->StepWorldState(wall_us, sink);
    if (!ok) return Refuse("at the end of the log");
    return {Format("paused at sim %.3f s", player->sim_s(wall_us))};
  }
  if (c == "loop") return Loop(w, player);
  if (c == "channels") return Channels(w, player);
  if (c == "markers") return {MarkerList(player->index())};
  if (c == "status") return {StatusLine(*player, wall_us)};
  if (c == "help") return {kCommandHelp};
  if (c == "quit" || c == "q") return {"", true, true};
  return Refuse("unknown command '" + line + "'; " + kCommandHelp);
}

std::string StatusLine(const Player& player, int64_t wall_us) {
  const LogIndex& index = player.index();
  const Playhead& head = player.playhead();
  const double session_s = 1e-6 * static_cast<double>(player.position_log_us(wall_us) - index.first_log_us);
  char text[256];
  std::snprintf(text, sizeof(text), "%s %.2fx  sim %.2f s  session %s / %s", head.playing() ? "playing" : "paused ",
                head.speed(), player.sim_s(wall_us), SessionClock(session_s).c_str(),
                SessionClock(index.duration_s()).c_str());
  std::string line = text;
  if (head.looping()) {
    const StateEntry* a = index.StateAtLog(head.loop_begin());
    const StateEntry* b = index.StateAtLog(head.loop_end());
    line += Format("  loop sim %.1f-%.1f s", a ? a->sim_us * 1e-6 : 0.0, b ? b->sim_us * 1e-6 : 0.0);
  }
  if (!player.channels().empty()) line += "  (channel filter on)";
  if (player.at_end()) line += "  END";
  return line;
}

std::string MarkerList(const LogIndex& index) {
  std::string out;
  for (const Marker& m : index.markers) {
    char text[96];
    std::snprintf(text, sizeof(text), "%s  sim %8.2f s  %-12s ",
                  SessionClock(1e-6 * static_cast<double>(m.log_us - index.first_log_us)).c_str(), m.sim_us * 1e-6,
                  m.kind.c_str());
    out += text + m.text + "\n";
  }
  return out.empty() ? "no markers in this log" : out;
}

}  // namespace rig::replay
