#include "console/console_app.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "assessment/summary_precision.h"
#include "crane/axis_control.h"
#include "crane_msgs/lcmt_heartbeat.hpp"
#include "transport/channels.h"

namespace rig::console {
namespace {

int64_t SteadyNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int64_t WallNowUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// A plan that first sees the session this much after its first step started late.
constexpr double kLateStartS = 0.5;

int64_t Us(double seconds) { return static_cast<int64_t>(std::llround(seconds * 1e6)); }

// A stick change worth a message of its own: an axis left or came back to neutral by more than
// jitter (kStickHysteresis: a stick resting on the neutral line sends nothing early), or moved
// by at least kStickStep (a fifth of full deflection: an analog stick's jitter is far smaller).
constexpr double kStickNeutral = 0.05;
constexpr double kStickHysteresis = 0.03;
constexpr double kStickStep = 0.2;
bool SticksMoved(const crane::OperatorCommand& sent, const crane::OperatorCommand& now) {
  const std::array<double, crane::kAxisCount> a = crane::SticksOf(sent), b = crane::SticksOf(now);
  for (int i = 0; i < crane::kAxisCount; ++i) {
    const double change = std::abs(a[i] - b[i]);
    if ((std::abs(a[i]) < kStickNeutral) != (std::abs(b[i]) < kStickNeutral) && change >= kStickHysteresis) return true;
    if (change >= kStickStep) return true;
  }
  return false;
}

CommandBuilderSettings BuilderSettings(const ConsoleOptions& o, bool scripted) {
  CommandBuilderSettings s;
  s.station_id = o.station_id;
  s.crane_index = o.crane_index;
  s.first_sequence = WallNowUs();
  s.require_neutral_after_loss = !scripted;
  // A human claims with the claim key. A scripted trainee, and a headless console without a
  // script (a station that only holds its crane at neutral), claim from the start.
  s.claim_at_start = scripted || o.headless;
  return s;
}

nlohmann::json CraneJson(const crane_msgs::lcmt_crane_state& c) {
  const CraneFigures f = FiguresOf(c);
  return {{"name", f.name},
          {"crane_index", f.crane_index},
          {"travel_m", f.travel_m},
          {"slew_deg", f.slew_deg},
          {"boom_angle_deg", f.boom_angle_deg},
          {"working_radius_m", f.working_radius_m},
          {"rope_length_m", f.rope_length_m},
          {"hook_load_t", f.hook_load_t},
          {"capacity_pct", f.capacity_pct},
          {"lmi_state", c.lmi_state},
          {"blocked", f.blocked},
          {"tandem_ok", f.tandem_ok},
          {"cable_angle_deg", f.cable_angle_deg},
          {"rigging_attached", f.rigging_attached},
          {"control_state", ControlStateName(f.control_state)},
          {"owner_station", f.owner_station}};
}

}  // namespace

ConsoleApp::ConsoleApp(const ConsoleOptions& options, lcm::LCM* lcm, FrontEnd* front_end,
                       const physics::Scenario* scenario, const physics::Plan* plan, ConsoleAppSettings settings,
                       const transport::SessionIdentity* identity)
    : options_(options),
      lcm_(lcm),
      front_end_(front_end),
      scenario_(scenario),
      site_(SiteOf(scenario)),
      plan_(plan),
      settings_(settings),
      model_(options.crane_index, options.station_id, settings.link_timeout_s),
      builder_(BuilderSettings(options, plan != nullptr)) {
  if (plan != nullptr && scenario == nullptr) {
    throw std::invalid_argument("ConsoleApp: a script needs the scenario it was written for");
  }
  if (plan != nullptr && options.replay) {
    throw std::invalid_argument("ConsoleApp: a replay console runs no script (it drives nothing)");
  }
  if (plan != nullptr) {
    plan_world_ = std::make_unique<ConsolePlanWorld>(*scenario, options.crane_index);
    runner_ = std::make_unique<physics::PlanRunner>(*plan, *plan_world_);
  }
  transport::SafeSubscriberOptions subscriber_options = transport::DefaultSafeSubscriberOptions();
  std::unique_ptr<transport::Signer> signer;
  if (options.replay) {
    // Recorded signatures: their age is not checked, and a counter that goes back is a seek.
    model_.set_replay(true);
    subscriber_options.replay_listener = true;
    if (identity != nullptr && identity->roster != nullptr) {
      subscriber_options.verifier =
          std::make_shared<transport::Verifier>(*identity->roster, transport::ReplayListenerSettings());
    }
  } else if (identity != nullptr) {
    subscriber_options.verifier = std::make_shared<transport::Verifier>(*identity->roster);
    signer = std::make_unique<transport::Signer>(*identity->roster, identity->key);
  }
  subscriber_ = std::make_unique<transport::SafeSubscriber>(lcm_, subscriber_options);
  // A replay console has no publisher: nothing it does can reach the wire.
  if (!options.replay) publisher_ = std::make_unique<transport::Publisher>(lcm_, std::move(signer));
  subscriber_->Subscribe<crane_msgs::lcmt_world_state>(
      transport::kWorldStateChannel,
      [this](const crane_msgs::lcmt_world_state& m, const lcm::ReceiveBuffer&) { OnWorldState(m); });
  subscriber_->Subscribe<crane_msgs::lcmt_alarm>(
      transport::kEventsChannel,
      [this](const crane_msgs::lcmt_alarm& m, const lcm::ReceiveBuffer&) { model_.OnEvent(m, SteadyNowUs()); });
  subscriber_->Subscribe<crane_msgs::lcmt_heartbeat>(
      transport::kHeartbeatChannel,
      [this](const crane_msgs::lcmt_heartbeat& m, const lcm::ReceiveBuffer&) { model_.OnHeartbeat(m, subscriber_->sender() != nullptr ? subscriber_->sender()->id : "", SteadyNowUs());
      });
}

ConsoleApp::~ConsoleApp() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    thread_stop_ = true;
  }
  wake_.notify_all();
  if (command_thread_.joinable()) command_thread_.join();
}

void ConsoleApp::OnWorldState(const crane_msgs::lcmt_world_state& world) {
  const int64_t now = SteadyNowUs();
  if (!model_.OnWorldState(world, now)) {
    subscriber_->Refuse(transport::DecodeError::kOutOfRange, "sim time jumps far ahead of the last world state");
    return;
  }
  const std::string epoch = model_.TakeEpochChange();
  if (!epoch.empty()) OnEpochChange(epoch);
  if (runner_ == nullptr || plan_done_) return;
  if (!plan_world_->has_world_state() && !plan_->steps.empty() &&
      static_cast<double>(world.utime) * 1e-6 > plan_->steps.front().at_s + kLateStartS) {
    // Relative gotos take their targets from the joints when a step is applied; a console that
    // applies them later than its partner's console disagrees with it about the partner's target
    // (and a `reached` on both cranes may never come). Both consoles must see the plan start.
    std::fprintf(stderr,
                 "operator-console: warning: the plan starts late, at t = %.1f s of the session "
                 "(first step at %.1f s); start both consoles before physics runs\n",
                 static_cast<double>(world.utime) * 1e-6, plan_->steps.front().at_s);
  }
  plan_world_->SetWorldState(world);
  if (!runner_->Update(plan_world_.get())) plan_done_ = true;
  Refresh(now, false);  // the new sticks go out with the next command, not a loop later
}

void ConsoleApp::OnEpochChange(const std::string& reason) {
  if (options_.replay) {  // the player moved: nothing to hold, claim or interrupt
    std::fprintf(stderr, "operator-console: %s\n", reason.c_str());
    return;
  }
  std::fprintf(stderr, "operator-console: %s: %s\n", reason.c_str(),
               runner_ != nullptr ? "the plan is interrupted (it does not carry on against a reset world)"
                                  : "crane held; the operator claims it again");
  if (runner_ != nullptr) {
    if (!plan_done_) interrupted_ = reason;
    plan_done_ = true;
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  builder_.DropClaim();
}

void ConsoleApp::Refresh(int64_t now_us, bool neutral) {
  std::lock_guard<std::mutex> lock(mutex_);
  Shared& s = shared_;
  const StickInput before = s.input;
  if (runner_ != nullptr) {
    // Like a person after a hold: sticks to neutral with the dead-man held until physics has
    // re-armed the crane, then the plan's sticks again.
    const crane_msgs::lcmt_crane_state* own = model_.own_crane();
    const bool running = own != nullptr && own->control_state == 0;
    s.input.sticks = running ? plan_world_->own_command() : crane::OperatorCommand();
    s.input.dead_man = true;
    s.input.tie |= plan_world_->TakeTieRequest();
    s.input.release |= plan_world_->TakeReleaseRequest();
  } else {
    s.input.sticks = input_.sticks;
    s.input.dead_man = input_.dead_man;
    s.input.tie |= input_.tie;
    s.input.release |= input_.release;
    s.input.claim |= input_.claim;
    s.input.release_claim |= input_.release_claim;
  }
  // A window keeps its e-stop and reset, also with a script; a script may press and reset too.
  const bool script_e_stop = runner_ != nullptr && plan_world_->e_stop();
  const bool script_reset = runner_ != nullptr && plan_world_->TakeResetRequest();
  s.input.e_stop = input_.e_stop || script_e_stop;
  s.input.e_stop_reset |= input_.e_stop_reset || script_reset;
  input_.tie = input_.release = input_.claim = input_.release_claim = input_.e_stop_reset = false;
  s.link_ok = model_.link_ok();
  s.neutral = s.neutral || neutral;
  s.refreshed_us = now_us;
  auto new_edge = [](bool now, bool was) { return now && !was; };
  const bool sticks_moved = SticksMoved(s.sent_sticks, s.input.sticks) &&
                            now_us - s.stick_sent_us >= Us(settings_.stick_send_gap_s);
  if (sticks_moved) {
    s.sent_sticks = s.input.sticks;
    s.stick_sent_us = now_us;
  }
  if (sticks_moved || s.input.dead_man != before.dead_man || s.input.e_stop != before.e_stop || new_edge(s.input.tie, before.tie) ||
      new_edge(s.input.release, before.release) || new_edge(s.input.claim, before.claim) ||
      new_edge(s.input.release_claim, before.release_claim) || new_edge(s.input.e_stop_reset, before.e_stop_reset)) {
    s.send_now = true;
    wake_.notify_all();
  }
}

void ConsoleApp::CommandThread() {
  const int64_t period_us = Us(settings_.command_period_s);
  const int64_t stale_us = Us(settings_.input_stale_s);
  std::unique_lock<std::mutex> lock(mutex_);
  int64_t next = SteadyNowUs();
  while (!thread_stop_) {
    const std::chrono::steady_clock::time_point due{std::chrono::microseconds(next)};
    wake_.wait_until(lock, due, [this] { return thread_stop_ || shared_.send_now; });
    if (thread_stop_) break;
    const int64_t now = SteadyNowUs();
    const bool early = now < next;  // a button changed: an extra message, the ticks stay put
    shared_.send_now = false;
    StickInput input = shared_.input;
    bool link_ok = shared_.link_ok;
    // Requests are sent once (then pulsed by the builder).
    shared_.input.tie = shared_.input.release = shared_.input.claim = shared_.input.release_claim = false;
    shared_.input.e_stop_reset = false;
    if (shared_.neutral) {
      input.sticks = crane::OperatorCommand();
      input.tie = input.release = false;
    }
    const bool stale = now - shared_.refreshed_us > stale_us;  // the loop is stuck: nobody watches the sticks
    if (stale) {
      const bool e_stop = shared_.input.e_stop;
      input = StickInput();
      input.e_stop = e_stop;
      link_ok = false;
    }
    if (stale != shared_.stalled) ReportStall(stale, now - shared_.refreshed_us);
    const crane_msgs::lcmt_operator_command message = builder_.Next(input, link_ok, WallNowUs(), now);
    shared_.last_command = message;
    ++shared_.commands_in_window;
    lock.unlock();
    if (!publisher_->Publish(transport::kOperatorCommandChannel, message)) ++publish_failures_;
    lock.lock();
    if (early) continue;
    next += period_us;
    if (next < now) next = now + period_us;  // after a stall: no burst of catch-up messages
  }
}

void ConsoleApp::ReportStall(bool stalled, int64_t silent_us) {
  shared_.stalled = stalled;
  if (stalled) ++window_stalls_;
  const double wall_s = static_cast<double>(WallNowUs()) * 1e-6;
  if (stalled) {
    std::fprintf(stderr,
                 "operator-console: [wall %.3f s] the window loop has been silent for %.2f s: sending neutral sticks "
                 "without the dead-man (stall %lld)\n",
                 wall_s, static_cast<double>(silent_us) * 1e-6, static_cast<long long>(window_stalls_.load()));
  } else {
    std::fprintf(stderr, "operator-console: [wall %.3f s] the window loop is back%s\n", wall_s,
                 settings_.input_stale_s > 0 && builder_.awaiting_neutral()
                     ? "; the sticks must return to neutral before they drive again"
                     : "");
  }
}

void ConsoleApp::PublishHeartbeat(int64_t now_us) {
  int64_t commands = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    commands = shared_.commands_in_window;
    shared_.commands_in_window = 0;
  }
  if (rate_window_start_us_ > 0 && now_us > rate_window_start_us_) {
    command_rate_hz_ = static_cast<double>(commands) * 1e6 / static_cast<double>(now_us - rate_window_start_us_);
  }
  rate_window_start_us_ = now_us;
  crane_msgs::lcmt_heartbeat hb{};
  hb.utime = WallNowUs();
  hb.process = "operator-console";
  hb.station_id = options_.station_id;
  hb.crane_index = static_cast<int8_t>(options_.crane_index);
  hb.rate_hz = static_cast<float>(command_rate_hz_);
  hb.rejected_packets = subscriber_->rejected_total();
  if (!publisher_->Publish(transport::kHeartbeatChannel, hb)) ++publish_failures_;
  ++heartbeats_sent_;
}

PlanStatus ConsoleApp::CurrentPlanStatus() const {
  PlanStatus s;
  if (runner_ == nullptr) return s;
  s.name = plan_->name;
  s.steps = plan_->steps.size();
  s.next_step = runner_->next_step();
  s.failed = runner_->failed();
  s.failure = runner_->failure();
  s.finished = plan_done_ && !s.failed;
  s.log = &runner_->log();
  return s;
}

RunResult ConsoleApp::Run(const std::atomic<bool>* stop) {
  RunResult result;
  const int64_t start_us = SteadyNowUs();
  const int64_t heartbeat_us = Us(settings_.heartbeat_period_s);
  const int64_t frame_us = Us(settings_.frame_period_s);
  int64_t next_heartbeat = start_us, next_frame = start_us;
  int64_t ending_until = -1;  // plan over: neutral sticks until then
  const bool scripted = runner_ != nullptr;
  const bool replay = options_.replay;  // listens only: no command thread, no heartbeats
  auto unfinished = [&]() { return scripted ? kExitPlanUnfinished : kExitOk; };
  if (!replay) {
    Refresh(start_us, false);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      thread_stop_ = false;
    }
    command_thread_ = std::thread([this] { CommandThread(); });
  }

  for (;;) {
    const int64_t now = SteadyNowUs();
    if (on_loop) on_loop(now);
    model_.Tick(now);
    if (stop != nullptr && stop->load()) {
      result = {unfinished(), "stopped by a signal", {}};
      break;
    }
    if (options_.duration_s > 0.0 && now - start_us >= Us(options_.duration_s) && ending_until < 0) {
      result = {unfinished(), "duration elapsed", {}};
      break;
    }
    if (!scripted && !replay && front_end_ == nullptr && model_.world() != nullptr && model_.world()->run_state >= 2) {
      result = {kExitOk, std::string("session ") + RunStateName(model_.world()->run_state), {}};
      break;
    }
    if (plan_done_ && ending_until < 0) ending_until = now + Us(settings_.end_neutral_s);
    if (ending_until >= 0 && now >= ending_until) {
      if (!interrupted_.empty()) {
        result = {kExitPlanInterrupted, "plan interrupted: " + interrupted_, {}};
      } else if (runner_->failed()) {
        result = {kExitPlanFailed, "plan failed: " + runner_->failure(), {}};
      } else {
        result = {kExitOk, "plan finished", {}};
      }
      break;
    }
    if (front_end_ != nullptr) {
      RawControls raw;
      if (!front_end_->Poll(&raw)) {
        result = {unfinished(), "closed by the operator", {}};
        break;
      }
      if (!replay) controls_.Update(raw, now, &input_);  // a replay's keys drive nothing
    }
    if (scripted) input_.tie = input_.release = false;  // with a script the plan does the rigging
    if (!replay) Refresh(now, ending_until >= 0);
    if (!replay && now >= next_heartbeat) {
      PublishHeartbeat(now);
      next_heartbeat = std::max(next_heartbeat + heartbeat_us, now);
    }
    // A frame drawn on an earlier turn is shown once the GL has finished it; none is drawn before.
    const bool frame_waits = front_end_ != nullptr && !front_end_->Present();
    if (front_end_ != nullptr && !frame_waits && now >= next_frame) {
      LocalControls local;
      crane_msgs::lcmt_operator_command last_command;
      bool claimed = false;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        local.awaiting_neutral = builder_.awaiting_neutral();
        last_command = shared_.last_command;
        claimed = builder_.claimed();
      }
      local.claimed = claimed;
      const double sent[crane::kAxisCount] = {last_command.travel_forward, last_command.slew_left,
                                              last_command.boom_up, last_command.hoist_up};
      for (int axis = 0; axis < crane::kAxisCount; ++axis) {
        if (std::abs(sent[axis]) >= 0.05) local.deflected_mask |= 1 << axis;
      }
      local.e_stop = input_.e_stop;
      if (!input_.e_stop) e_stop_pressed_us_ = -1;
      else if (e_stop_pressed_us_ < 0) e_stop_pressed_us_ = now;
      const crane_msgs::lcmt_crane_state* own = model_.own_crane();
      local.e_stop_unconfirmed = input_.e_stop && now - e_stop_pressed_us_ > 500000 &&
                                 (own == nullptr || own->control_state != 2);
      local.dead_man = scripted || input_.dead_man;
      local.scripted = scripted;
      const std::vector<Banner> banners = model_.Banners(local, now);
      const PlanStatus plan = CurrentPlanStatus();
      StickInput shown = input_;
      if (scripted) shown.sticks = plan_world_->own_command();
      const FrameView view{model_,
                           last_command,
                           shown,
                           banners,
                           scripted ? &plan : nullptr,
                           now,
                           command_rate_hz_,
                           subscriber_->rejected_total(),
                           claimed,
                           controls_.reset_progress(now),
                           scenario_,
                           site_};
      front_end_->Draw(view);
      next_frame = std::max(next_frame + frame_us, now);
    }
    int64_t wake = replay ? now + 20000 : next_heartbeat;
    if (front_end_ != nullptr) wake = std::min(wake, next_frame);
    const int64_t longest_wait_us = front_end_ != nullptr && !replay ? Us(settings_.input_poll_s) : 20000;
    const int64_t wait_us = std::clamp<int64_t>(wake - SteadyNowUs(), 0, longest_wait_us);
    subscriber_->HandleFor(static_cast<int>((wait_us + 999) / 1000));
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    thread_stop_ = true;
  }
  wake_.notify_all();
  if (command_thread_.joinable()) command_thread_.join();
  // A last neutral message with the dead-man and the claim released: physics holds the crane
  // and frees it at once instead of waiting for its watchdog.
  if (!replay) {
    const crane_msgs::lcmt_operator_command last = builder_.Closing(WallNowUs(), input_.e_stop);
    if (!publisher_->Publish(transport::kOperatorCommandChannel, last)) ++publish_failures_;
    shared_.last_command = last;
  }
  result.summary = Summary(result, static_cast<double>(SteadyNowUs() - start_us) * 1e-6);
  return result;
}

nlohmann::json ConsoleApp::Summary(const RunResult& result, double wall_s) const {
  nlohmann::json j;
  j["process"] = "operator-console";
  j["station_id"] = options_.station_id;
  j["crane"] = options_.crane_name;
  j["crane_index"] = options_.crane_index;
  j["exit_code"] = result.exit_code;
  j["exit_reason"] = result.reason;
  j["wall_time_s"] = wall_s;
  j["commands_sent"] = builder_.sent();
  j["heartbeats_sent"] = heartbeats_sent_;
  j["publish_failures"] = publish_failures_.load();
  j["window_loop_stalls"] = window_stalls_.load();
  j["world_states_received"] = model_.world_states_received();
  j["events_received"] = model_.events_received();
  j["heartbeats_received"] = model_.heartbeats_received();
  j["rejected_packets"] = subscriber_->rejected_total();
  nlohmann::json by_channel = nlohmann::json::object();
  for (const char* channel : {transport::kWorldStateChannel, transport::kEventsChannel, transport::kHeartbeatChannel}) {
    by_channel[channel] = {{"accepted", subscriber_->accepted(channel)}, {"rejected", subscriber_->rejected(channel)}};
  }
  j["channels"] = by_channel;
  j["physics_link_losses"] = model_.link_losses();
  j["physics_restarts"] = model_.physics_restarts();
  j["refused_time_jumps"] = model_.refused_time_jumps();
  j["signed"] = publisher_ != nullptr && publisher_->signing();
  j["replay"] = options_.replay;
  if (options_.replay) {
    const bool any = model_.world_states_received() > 0;
    j["replay_seen"] = {{"seeks", model_.replay_seeks()},
                        {"counter_resets", subscriber_->counter_resets()},
                        {"verified", subscriber_->verifying()},
                        {"lowest_sim_time_s", any ? static_cast<double>(model_.lowest_utime()) * 1e-6 : 0.0},
                        {"highest_sim_time_s", any ? static_cast<double>(model_.highest_utime()) * 1e-6 : 0.0}};
  }
  // A link that fell silent after physics said it had finished was not lost: physics ended.
  const bool physics_finished = model_.world() != nullptr && model_.world()->run_state == 2;
  j["physics_link_at_exit"] = physics_finished ? "physics ended the session" : LinkStateName(model_.link());
  const crane_msgs::lcmt_crane_state* own = model_.own_crane();
  j["final_crane_state"] = own != nullptr ? CraneJson(*own) : nlohmann::json();
  j["last_sim_time_s"] = model_.world() != nullptr ? static_cast<double>(model_.world()->utime) * 1e-6 : 0.0;
  if (runner_ != nullptr) {
    const PlanStatus s = CurrentPlanStatus();
    j["plan"] = {{"file", plan_->source_file}, {"name", s.name},     {"steps", s.steps},     {"next_step", s.next_step},
                 {"finished", s.finished},     {"failed", s.failed},
                 {"failure", s.failure.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.failure)},
                 {"log", *s.log},
                 {"interrupted", interrupted_.empty() ? nlohmann::json(nullptr) : nlohmann::json(interrupted_)}};
  }
  return j;
}

bool WriteSummary(const std::string& path, const nlohmann::json& summary, std::string* error) {
  nlohmann::json rounded = summary;
  assessment::RoundForPeople(&rounded);  // for people: no 15.999999999999995 s
  std::ofstream out(path);
  if (out) out << rounded.dump(2) << "\n";
  out.close();  // a full disk shows here, not before
  if (!out) {
    *error = "cannot write " + path;
    return false;
  }
  return true;
}

}  // namespace rig::console
