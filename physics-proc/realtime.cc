#include "physics-proc/realtime.h"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <thread>

#include "crane_msgs/lcmt_heartbeat.hpp"
#include "crane_msgs/lcmt_instructor_command.hpp"
#include "crane_msgs/lcmt_session_notice.hpp"
#include "physics-proc/headless.h"
#include "physics-proc/journal.h"
#include "physics-proc/realtime_service.h"
#include "session/input_applier.h"
#include "physics-proc/world_messages.h"
#include "transport/channels.h"
#include "transport/subscriber.h"

namespace rig::physics_proc {
namespace realtime_internal {

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

namespace {

std::vector<CraneLinkStatus> LinkStatus(const CraneLinks& links) {
  std::vector<CraneLinkStatus> status;
  for (int c = 0; c < links.crane_count(); ++c) {
    const CraneDrive& d = links.drive(c);
    status.push_back({static_cast<int8_t>(d.state), static_cast<int8_t>(d.interlock_mask), links.owner(c),
                      d.e_stop_station});
  }
  return status;
}

std::string ResolveUrl(const RealtimeOptions& o) {
  if (o.identity.roster == nullptr) throw std::runtime_error("physics-proc: the real-time service needs a roster and key");
  return transport::ResolveLcmUrl(o.lcm_url.empty() ? o.identity.roster->lcm_url : o.lcm_url);
}

transport::SafeSubscriberOptions VerifyingOptions(const RealtimeOptions& o) {
  transport::SafeSubscriberOptions s = transport::DefaultSafeSubscriberOptions();
  s.verifier = std::make_shared<transport::Verifier>(*o.identity.roster);
  return s;
}

}  // namespace

Service::Service(physics::Simulation* sim, const RealtimeOptions& options)
    : sim_(sim),
      options_(options),
      url_(ResolveUrl(options)),
      lcm_(url_),
      subscriber_((lcm_.good() ? &lcm_ : throw std::runtime_error("physics-proc: cannot open LCM at " + url_)),
                  VerifyingOptions(options)),
      publisher_(&lcm_, std::make_unique<transport::Signer>(*options.identity.roster, options.identity.key)),
      links_(sim->crane_names(), [&] {
        LinkSettings l = options.links;
        l.e_stop_holds_shared_load = sim->scenario().safety.e_stop_holds_shared_load;
        return l;
      }()),
      queue_(16384),  // 5 s of latency at 1 ms: 5000 drives a crane, both cranes, and the rest
      applier_(sim, &queue_, options.snapshots),
      pushed_drive_(static_cast<size_t>(sim->crane_count())),
      drive_pushed_(static_cast<size_t>(sim->crane_count()), false),
      drive_due_step_(static_cast<size_t>(sim->crane_count()), 0),
      frozen_reading_(static_cast<size_t>(sim->crane_count())),
      reading_frozen_(static_cast<size_t>(sim->crane_count()), false),
      stalled_(static_cast<size_t>(sim->crane_count()), false),
      scene_(MakeSceneDescription(sim->scenario())),
      dt_(sim->dt_s()) {
  SetPace(options.time_scale);
  track_.assessor.set_planned_curve(options.tailing_curve);
  track_at_snapshot_[0] = track_;  // the session's start (backtrack 0: restart)
  identity_.session_id = options.identity.roster->session_id;
  assess_every_ = std::max<int64_t>(1, std::llround(10.0 / dt_));
  identity_.boot_id = transport::RandomBootId();
  subscriber_.Subscribe<crane_msgs::lcmt_operator_command>(
      transport::kOperatorCommandChannel,
      [this](const crane_msgs::lcmt_operator_command& m, const lcm::ReceiveBuffer&) { OnCommand(m); });
  subscriber_.Subscribe<crane_msgs::lcmt_instructor_command>(
      transport::kInstructorCommandChannel,
      [this](const crane_msgs::lcmt_instructor_command& m, const lcm::ReceiveBuffer&) { OnInstructor(m); });
  subscriber_.Subscribe<crane_msgs::lcmt_session_notice>(
      transport::kSessionNoticeChannel,
      [this](const crane_msgs::lcmt_session_notice& m, const lcm::ReceiveBuffer&) { OnNotice(m); });
}

Station Service::StationOf(const transport::RosterMember& m) const {
  Station s;
  s.id = m.id;
  s.operates = m.role == transport::Role::kOperator;
  s.crane = s.operates ? sim_->CraneIndex(m.crane) : -1;
  s.instructor = m.role == transport::Role::kInstructor;
  return s;
}

void Service::OnCommand(const crane_msgs::lcmt_operator_command& cmd) {
  ++commands_;
  const Station by = StationOf(*subscriber_.sender());
  if (by.operates && StationFault(physics::FaultKind::kLinkLoss, by.crane) != nullptr) {
    ++commands_dropped_by_fault_;  // the instructor cut this station's link: its watchdog does the rest
    return;
  }
  const LinkVerdict v = links_.OnCommand(cmd, by, WallUs(), sim_->time_s());
  if (v == LinkVerdict::kRejectedIdentity || v == LinkVerdict::kRejectedWrongCrane ||
      v == LinkVerdict::kRejectedNotOwner || v == LinkVerdict::kRejectedBadCrane) {
    subscriber_.Refuse(transport::DecodeError::kNotAllowed,
                       std::string("command from ") + subscriber_.sender()->id + " for crane " +
                           std::to_string(cmd.crane_index) + ": " + LinkVerdictName(v));
  }
}

void Service::OnInstructor(const crane_msgs::lcmt_instructor_command& cmd) {
  const Station by = StationOf(*subscriber_.sender());
  if (cmd.station_id != by.id) {
    subscriber_.Refuse(transport::DecodeError::kNotAllowed, "instructor_command station_id is not its signer");
    return;
  }
  int64_t& last = instructor_sequences_[by.id];  // bounded: roster members only
  if (cmd.sequence == last) {  // the repeat of an action already taken: say again how it went
    if (cmd.action >= 5 && cmd.action <= 9 && last_instructor_event_.count(by.id) != 0) {
      publisher_.Publish(transport::kInstructorEventsChannel, last_instructor_event_[by.id]);
    }
    return;
  }
  if (cmd.sequence < last) {
    subscriber_.Refuse(transport::DecodeError::kReplayed, "instructor_command sequence " + std::to_string(cmd.sequence) +
                                                              " from " + by.id + " is older than its last one");
    return;
  }
  last = cmd.sequence;
  switch (cmd.action) {
    case 1:
      links_.EStop(cmd.crane_index, by, WallUs());
      break;
    case 2:
      links_.Reset(cmd.crane_index, by);
      break;
    case 3:
    case 4:
    case 5:
    case 6:
    case 7:
    case 8:
    case 9:
      PushInstructorInput(cmd, by.id);
      break;
    default:
      Alarm(kAlarmSession, 1, -1, "instructor action " + std::to_string(cmd.action) + " is not supported here");
      break;
  }
}

void Service::InstructorEvent(const std::string& by, int8_t severity, int crane, const std::string& text) {
  crane_msgs::lcmt_alarm a = MakeAlarm(sim_->time_s(), kAlarmInstructor, severity, static_cast<int8_t>(crane),
                                       text.substr(0, 200));
  publisher_.Publish(transport::kInstructorEventsChannel, a);
  if (!by.empty()) last_instructor_event_[by] = a;
  std::fprintf(stderr, "physics-proc: %s\n", text.c_str());
}

void Service::OnNotice(const crane_msgs::lcmt_session_notice& notice) {
  if (notice.sequence <= last_notice_sequence_) return;
  last_notice_sequence_ = notice.sequence;
  static const char* const kActions[] = {"the session goes on", "the session is paused", "the session stops"};
  const std::string text = "RECORDING FAILED: " + notice.text + " - " + kActions[notice.action];
  recording_alarm_ = text;
  Alarm(kAlarmSession, 2, -1, text);
  std::fprintf(stderr, "physics-proc: %s\n", text.c_str());
  notices_.push_back({{"sim_time_s", sim_->time_s()}, {"text", notice.text}, {"action", notice.action}});
  if (notice.action == 1) {
    paused_ = true;
    paused_by_ = "paused: the recording failed";
  }
  if (notice.action == 2) {
    finished_ = true;
    end_reason_ = "stopped: recording failed (" + notice.text + ")";
  }
}

void Service::Alarm(int8_t code, int8_t severity, int crane, const std::string& text) {
  crane_msgs::lcmt_alarm a = MakeAlarm(sim_->time_s(), code, severity, static_cast<int8_t>(crane), text);
  publisher_.Publish(transport::kEventsChannel, a);
}

void Service::PushDrives() {
  FollowStalls();
  for (int c = 0; c < sim_->crane_count(); ++c) {
    const CraneDrive& d = links_.drive(c);
    session::Input in;
    in.step = sim_->step_count();
    in.kind = session::InputKind::kDrive;
    in.crane = c;
    in.set_origin(links_.owner(c));
    // Float-rounded, as the journal carries them: a re-run applies exactly these values.
    in.sticks = {static_cast<float>(d.sticks.travel_forward), static_cast<float>(d.sticks.slew_left),
                 static_cast<float>(d.sticks.boom_up), static_cast<float>(d.sticks.hoist_up)};
    in.held = d.held;
    in.e_stop = d.e_stop;
    if (const physics::Fault* stuck = StationFault(physics::FaultKind::kStuckControl, c);
        stuck != nullptr && d.state == ControlState::kRunning) {
      // A stuck stick is what the zero-position interlock guards against: it acts only on an
      // axis the interlock has freed.
      const int axis = static_cast<int>(stuck->values[0]);
      double* axes[] = {&in.sticks.travel_forward, &in.sticks.slew_left, &in.sticks.boom_up, &in.sticks.hoist_up};
      if ((d.interlock_mask & (1u << axis)) == 0) *axes[axis] = static_cast<float>(stuck->values[1]);
    }
    const physics::Fault* late = StationFault(physics::FaultKind::kCommandLatency, c);
    const int64_t delay = late == nullptr ? 0 : std::llround(late->values[0] / dt_);
    const session::Input& last = pushed_drive_[static_cast<size_t>(c)];
    const bool stop = in.e_stop || (in.held && !(drive_pushed_[static_cast<size_t>(c)] && last.held));
    const bool same = drive_pushed_[static_cast<size_t>(c)] && last.held == in.held && last.e_stop == in.e_stop &&
                      last.sticks.travel_forward == in.sticks.travel_forward &&
                      last.sticks.slew_left == in.sticks.slew_left && last.sticks.boom_up == in.sticks.boom_up &&
                      last.sticks.hoist_up == in.sticks.hoist_up;
    int64_t& pending = drive_due_step_[static_cast<size_t>(c)];
    if (!same) {
      if (stop) {
        queue_.Cancel(session::InputKind::kDrive, c);  // a stop never waits behind a delayed drive
      } else {
        // Never before a drive still waiting (a latency that ends or shrinks must not let a newer
        // drive overtake an older one, which would then act last).
        in.step = std::max(in.step + delay, pending);
      }
      pending = in.step;
      if (queue_.Push(in)) {
        pushed_drive_[static_cast<size_t>(c)] = in;
        drive_pushed_[static_cast<size_t>(c)] = true;
      }
    }
    for (const auto& [requested, kind] : {std::pair{d.tie_requested, session::InputKind::kTie},
                                         std::pair{d.release_requested, session::InputKind::kRelease}}) {
      if (!requested) continue;
      session::Input r;
      r.step = std::max(sim_->step_count() + delay, pending);
      r.kind = kind;
      r.crane = c;
      r.set_origin(links_.owner(c));
      queue_.Push(r);
    }
    links_.TakeRequests(c);
  }
}

void Service::ApplyDue() {
  applier_.ApplyDue([this](const session::Input& in, const session::Outcome& o) { OnApplied(in, o); });
}

void Service::CheckEStops(int64_t now_us) {
  for (int c = 0; c < sim_->crane_count(); ++c) {
    const int64_t since = links_.e_stop_pending_since_us(c);
    if (since == 0) continue;
    const auto& v = sim_->control(c).joints.velocity;
    if (std::any_of(v.begin(), v.end(), [](double x) { return x != 0.0; })) continue;
    links_.MarkStopped(c);
    const double ms = (now_us - since) * 1e-3;
    const std::string& by = links_.drive(c).e_stop_station;
    char text[160];
    std::snprintf(text, sizeof text, "%s stopped %.1f ms after the e-stop from %s",
                  sim_->scenario().cranes[c].crane.name.c_str(), ms, by.c_str());
    Alarm(kAlarmEStop, 1, c, text);
    e_stops_.push_back({{"crane", sim_->scenario().cranes[c].crane.name}, {"by", by},
                        {"sim_time_s", sim_->time_s()}, {"stopped_after_ms", ms}});
  }
}

void Service::CheckSetDown() {
  // The lift has ended when the load stands (tilt above 80 deg) resting on supports for
  // end_after_set_down_s.
  if (options_.end_after_set_down_s < 0.0) return;
  const bool resting = sim_->load_supported_fraction() > 0.9 && sim_->load_tilt_rad() > 1.4;
  if (resting && supported_since_s_ < 0) supported_since_s_ = sim_->time_s();
  if (!resting) supported_since_s_ = -1.0;
  if (resting && sim_->time_s() - supported_since_s_ > options_.end_after_set_down_s) {
    finished_ = true;
    end_reason_ = "lift ended: the load stands set down";
  }
}

bool Service::StepDue(int64_t now_us) {
  if (paused_) {  // no step advances; what the instructor does meanwhile (resume, backtrack) applies
    PushDrives();
    ApplyDue();
  }
  if (paused_) {  // the clock restarts from now when resumed
    clock_origin_us_ = now_us;
    steps_since_origin_ = 0;
    return true;
  }
  int64_t due = static_cast<int64_t>((now_us - clock_origin_us_) * 1e-6 * scale_ / dt_) - steps_since_origin_;
  if (due > max_catch_up_) {
    ++overruns_;  // fell behind the wall clock: drop the backlog, keep the fixed step
    clock_origin_us_ = now_us;
    steps_since_origin_ = 0;
    due = 1;
  }
  for (int64_t k = 0; k < due; ++k) {
    links_.set_shared_load(sim_->readings(0).tied_slings > 0 && sim_->crane_count() > 1 &&
                               sim_->readings(1).tied_slings > 0,
                           now_us);
    PushDrives();
    ApplyDue();
    if (paused_) break;  // a pause applied before this step: it is not taken
    if (pace_changed_) {  // a new time scale: the batch was sized at the old one
      pace_changed_ = false;
      break;
    }
    if (!sim_->Step()) {
      std::fprintf(stderr, "physics-proc: %s\n", sim_->stop_reason().c_str());
      end_reason_ = "stopped by the numerical guard";
      return false;
    }
    ++steps_since_origin_;
    Track(*sim_, &track_);
    CheckEStops(WallUs());
    if (sim_->step_count() % assess_every_ == 0) PublishAssessment(false);
    session::Input snapshot;
    if (applier_.AutomaticSnapshotDue(&snapshot)) queue_.Push(snapshot);
    if (sim_->step_count() % world_every_ == 0) {
      PublishWorld(0);
      PublishEvents();
    }
  }
  return true;
}

// A part within the scenario's warning (severity 1) or alarm (2) distance of steel or the other crane.
void Service::AddClearanceAlarms(double time_s, std::vector<crane_msgs::lcmt_alarm>* out) const {
  const physics::ClearanceMonitor& monitor = sim_->clearance();
  for (size_t p = 0; p < monitor.parts().size(); ++p) {
    const physics::Clearance& c = monitor.clearances()[p];
    if (c.level == 0) continue;
    const std::string& part = monitor.parts()[p].name;
    char text[160];
    std::snprintf(text, sizeof text, "%s %.2f m from %s", part.c_str(), c.distance_m, monitor.ObstacleName(c).c_str());
    crane_msgs::lcmt_alarm a = MakeAlarm(time_s, kAlarmClearance, c.level, static_cast<int8_t>(monitor.parts()[p].crane),
                                         text, static_cast<float>(c.distance_m));
    a.object_a = part;
    a.object_b = monitor.ObstacleName(c);
    for (int i = 0; i < 3; ++i) a.position_m[i] = static_cast<float>(c.on_obstacle_m[i]);
    out->push_back(a);
  }
}

std::vector<crane_msgs::lcmt_alarm> Service::ActiveAlarms() const {
  std::vector<crane_msgs::lcmt_alarm> out;
  const double t = sim_->time_s();
  if (!recording_alarm_.empty()) out.push_back(MakeAlarm(t, kAlarmSession, 2, -1, recording_alarm_));
  if (paused_) out.push_back(MakeAlarm(t, kAlarmSession, 1, -1, paused_by_));
  for (int i = 0; i < sim_->crane_count(); ++i) {
    const auto& r = sim_->readings(i);
    const std::string& name = sim_->scenario().cranes[i].crane.name;
    if (r.lmi.state == crane::LmiState::kBlocking) {
      const std::string why = r.lmi.tandem_blocking ? ": tandem rule broken" : "";
      const std::string where = r.lmi.rated ? " at " + std::to_string(int(r.lmi.filtered_capacity_pct)) + " % of chart"
                                            : ": radius outside the chart (not rated)";
      out.push_back(MakeAlarm(t, kAlarmLmiBlock, 2, i, name + where + why + ": moment-raising motions blocked",
                              static_cast<float>(std::min(r.lmi.filtered_capacity_pct, 1e6))));
    } else if (r.lmi.state == crane::LmiState::kWarning) {
      const int warn_pct = static_cast<int>(std::lround(100.0 * sim_->scenario().cranes[i].crane.lmi_warn_fraction));
      out.push_back(MakeAlarm(t, kAlarmLmiWarning, 1, i,
                              name + " above " + std::to_string(warn_pct) + " % of chart (LMI reading " +
                                  std::to_string(int(r.lmi.filtered_capacity_pct)) + " %)",
                              static_cast<float>(r.lmi.filtered_capacity_pct)));
    }
    if (!r.lmi.tandem_ok && r.tied_slings > 0) {
      out.push_back(MakeAlarm(t, kAlarmTandem, 1, i, name + ": 1.2 x hook load exceeds chart"));
    }
    const CraneDrive& d = links_.drive(i);
    if (d.e_stop) {
      out.push_back(MakeAlarm(t, kAlarmEStop, 2, i, name + " e-stop latched by " + d.e_stop_station));
    } else if (d.state == ControlState::kLinkLost) {
      out.push_back(MakeAlarm(t, kAlarmLinkLost, 1, i, name + " held: link to its station lost"));
    }
  }
  AddClearanceAlarms(t, &out);
  const auto& events = sim_->events();
  for (auto it = events.rbegin(); it != events.rend() && out.size() < 16; ++it) {
    if (it->time_s < t - 2.0) break;
    if (it->clash) out.push_back(MakeCollisionAlarm(*it, sim_->crane_names()));
  }
  return out;
}

void Service::PublishWorld(int8_t run_state) {
  const int8_t state = sim_->stopped() ? 3 : (paused_ && run_state == 0 ? 1 : run_state);
  crane_msgs::lcmt_world_state ws = MakeWorldState(*sim_, rtf_, state, LinkStatus(links_), ActiveAlarms(), identity_);
  ApplyDisplayFaults(&ws);
  publisher_.Publish(transport::kWorldStateChannel, ws);
  ++world_states_;
}

void Service::PublishAssessment(bool final) {
  const assessment::Figures f = track_.assessor.Now(*sim_);
  // While the lift runs: the score so far (a lift not yet set down is not failed yet).
  const std::string line = "assessment at sim " + std::to_string(static_cast<int>(sim_->time_s())) + " s: " +
                           (final ? "score " : "score so far ") + assessment::OneLine(f, assessment::Grade(f, options_.weights, final));
  if (final) {
    Alarm(kAlarmSession, 0, -1, line.substr(0, 200));
  } else {
    InstructorEvent("", 0, -1, line.substr(0, 200));
  }
}

void Service::PublishEvents() {
  for (LinkEvent& e : links_.TakeEvents()) {
    std::fprintf(stderr, "physics-proc: %s\n", e.text.c_str());
    Alarm(e.code, e.alarm ? 2 : 0, e.crane, e.text);
  }
  const auto& ev = sim_->events();
  for (; events_published_ < ev.size(); ++events_published_) {
    if (!ev[events_published_].clash) continue;
    publisher_.Publish(transport::kEventsChannel, MakeCollisionAlarm(ev[events_published_], sim_->crane_names()));
  }
}

void Service::PublishPeriodic(int64_t now_us) {
  if (now_us >= next_scene_us_) {
    next_scene_us_ += static_cast<int64_t>(1e6 / options_.scene_hz);
    for (auto& chunk : scene_) {
      chunk.utime = std::llround(sim_->time_s() * 1e6);
      publisher_.Publish(transport::kSceneDescriptionChannel, chunk);
    }
  }
  // While paused no step publishes; the stations still get the (unchanging) state at the rate.
  if (paused_ && now_us - paused_published_us_ > static_cast<int64_t>(1e6 / options_.world_state_hz)) {
    paused_published_us_ = now_us;
    PublishWorld(1);
    PublishEvents();
  }
  PublishFaultStatus(now_us);
  if (now_us >= next_heartbeat_us_) {
    next_heartbeat_us_ += static_cast<int64_t>(1e6 / options_.heartbeat_hz);
    const double window_s = std::max(1e-6, (now_us - rate_window_us_) * 1e-6);
    rtf_ = std::max<int64_t>(0, sim_->step_count() - steps_at_last_rate_) * dt_ / window_s;
    steps_at_last_rate_ = sim_->step_count();
    rate_window_us_ = now_us;
    crane_msgs::lcmt_heartbeat hb;
    hb.utime = now_us;
    hb.process = "physics-proc";
    hb.station_id = options_.identity.key.id;
    hb.crane_index = -1;
    hb.rate_hz = static_cast<float>(rtf_ / dt_);
    hb.rejected_packets = subscriber_.rejected_total();
    publisher_.Publish(transport::kHeartbeatChannel, hb);
  }
}

nlohmann::json Service::Run(const std::atomic<bool>* stop) {
  const int64_t start_us = WallUs();
  clock_origin_us_ = next_scene_us_ = next_heartbeat_us_ = rate_window_us_ = start_us;
  char text[160];
  std::snprintf(text, sizeof text, "physics-proc started: session %s, boot %016llx",
                identity_.session_id.c_str(), static_cast<unsigned long long>(identity_.boot_id));
  std::fprintf(stderr, "physics-proc: %s\n", text);
  Alarm(kAlarmSession, 0, -1, text);
  while (!(stop && stop->load()) && !finished_) {
    // Commands already queued count before the watchdog looks at the links: a physics-proc that
    // was itself delayed must not declare a link lost with the station's commands waiting.
    subscriber_.HandleFor(0, 200);
    const int64_t now = WallUs();
    if (options_.duration_s > 0 && now - start_us > options_.duration_s * 1e6) break;
    links_.Tick(now, sim_->time_s());
    if (!StepDue(now)) break;
    CheckSetDown();
    PublishPeriodic(now);
    // Wait for traffic until the next step is due: whole milliseconds in LCM, the rest asleep,
    // so the loop does not spin a core between 1 ms steps.
    const int64_t next_step_us = clock_origin_us_ + static_cast<int64_t>((steps_since_origin_ + 1) * dt_ / scale_ * 1e6);
    const int64_t wait_us = paused_ ? 5000 : next_step_us - WallUs();
    if (wait_us >= 1000) {
      subscriber_.HandleFor(static_cast<int>(std::min<int64_t>(wait_us / 1000, 5)), 200);
    } else if (wait_us > 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(wait_us));
    }
  }
  if (end_reason_.empty()) end_reason_ = stop && stop->load() ? "stopped by a signal" : "duration elapsed";
  PublishEvents();
  PublishAssessment(true);
  // Tell the stations the session is over (run_state 2 finished, 3 stopped by the guard).
  for (int k = 0; k < 3; ++k) PublishWorld(2);
  return Summary((WallUs() - start_us) * 1e-6);
}

nlohmann::json Service::Summary(double wall_s) const {
  nlohmann::json j = SessionSummary(*sim_, track_, wall_s, options_.weights);
  j["mode"] = "realtime";
  j["lcm_url"] = url_;
  j["session_id"] = identity_.session_id;
  j["boot_id"] = identity_.boot_id;
  j["end_reason"] = end_reason_;
  j["overruns"] = overruns_;
  j["time_scale"] = scale_;
  j["world_states_published"] = world_states_;
  j["publish_failures"] = publisher_.failures();
  j["commands_received"] = commands_;
  j["rejected_packets"] = subscriber_.rejected_total();
  j["transport_summary"] = subscriber_.Summary();
  nlohmann::json rejected;
  for (int i = 1; i < transport::kDecodeErrorCount; ++i) {
    const auto reason = static_cast<transport::DecodeError>(i);
    int64_t n = 0;
    for (const char* channel : transport::kAllChannels) n += subscriber_.rejected(channel, reason);
    if (n > 0) rejected[transport::DecodeErrorName(reason)] = n;
  }
  j["rejected_by_reason"] = rejected;
  j["link_losses"] = links_.link_losses();
  j["last_link_loss_detect_s"] = links_.last_loss_detect_s();
  j["commands_rejected"] = {{"not_owner", links_.rejected(LinkVerdict::kRejectedNotOwner)},
                            {"unclaimed", links_.rejected(LinkVerdict::kIgnoredUnclaimed)},
                            {"stale_sequence", links_.rejected(LinkVerdict::kIgnoredStale)},
                            {"bad_crane", links_.rejected(LinkVerdict::kRejectedBadCrane)},
                            {"wrong_crane", links_.rejected(LinkVerdict::kRejectedWrongCrane)},
                            {"identity", links_.rejected(LinkVerdict::kRejectedIdentity)}};
  j["e_stops"] = e_stops_;
  j["recording_notices"] = notices_;
  j["refused_releases"] = refused_releases_;
  j["inputs_journalled"] = journal_index_;
  j["input_queue_dropped"] = queue_.dropped();
  j["commands_dropped_by_link_loss_fault"] = commands_dropped_by_fault_;
  j["backtracks"] = applier_.backtracks();
  j["epoch"] = identity_.epoch;
  nlohmann::json snaps = nlohmann::json::array();
  for (const session::Snapshot* s : applier_.snapshots().List()) {
    snaps.push_back({{"number", s->number}, {"sim_time_s", s->time_s}, {"step", s->step}, {"automatic", s->automatic},
                     {"label", s->label}});
  }
  j["snapshots_kept"] = snaps;
  j["lift_ended"] = finished_ && end_reason_.rfind("lift ended", 0) == 0 && !sim_->stopped();
  return j;
}

}  // namespace realtime_internal

nlohmann::json RunRealtime(physics::Simulation* sim, const RealtimeOptions& options, const std::atomic<bool>* stop) {
  realtime_internal::Service service(sim, options);
  return service.Run(stop);
}

}  // namespace rig::physics_proc
