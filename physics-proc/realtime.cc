#include "physics-proc/realtime.h"

#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "crane_msgs/lcmt_heartbeat.hpp"
#include "physics-proc/headless.h"
#include "physics-proc/world_messages.h"
#include "transport/channels.h"
#include "transport/subscriber.h"

namespace rig::physics_proc {
namespace {

using Clock = std::chrono::steady_clock;

int64_t WallUs() {
  return std::chrono::duration_cast<std::chrono::microseconds>(Clock::now().time_since_epoch()).count();
}

// Active alarms for the world state: LMI and tandem per crane, held / e-stop, and the clashes
// of the last two seconds.
std::vector<crane_msgs::lcmt_alarm> ActiveAlarms(const physics::Simulation& sim, const CraneLinks& links) {
  std::vector<crane_msgs::lcmt_alarm> out;
  for (int i = 0; i < sim.crane_count(); ++i) {
    const auto& r = sim.readings(i);
    const std::string& name = sim.scenario().cranes[i].crane.name;
    if (r.lmi.state == crane::LmiState::kBlocking) {
      out.push_back(MakeAlarm(sim.time_s(), kAlarmLmiBlock, 2, i, name + " at " + std::to_string(int(r.lmi.capacity_pct)) +
                                                                      " % of chart: motions blocked",
                              static_cast<float>(r.lmi.capacity_pct)));
    } else if (r.lmi.state == crane::LmiState::kWarning) {
      out.push_back(MakeAlarm(sim.time_s(), kAlarmLmiWarning, 1, i, name + " above 90 % of chart",
                              static_cast<float>(r.lmi.capacity_pct)));
    }
    if (!r.lmi.tandem_ok && r.tied_slings > 0) {
      out.push_back(MakeAlarm(sim.time_s(), kAlarmTandem, 1, i, name + ": 1.2 x hook load exceeds chart"));
    }
    const CraneDrive& d = links.drive(i);
    if (d.e_stop) {
      out.push_back(MakeAlarm(sim.time_s(), kAlarmEStop, 2, i, name + " e-stop latched by " + d.e_stop_station));
    } else if (d.state == ControlState::kLinkLost) {
      out.push_back(MakeAlarm(sim.time_s(), kAlarmLinkLost, 1, i, name + " held: link to its station lost"));
    }
  }
  const auto& events = sim.events();
  for (auto it = events.rbegin(); it != events.rend() && out.size() < 16; ++it) {
    if (it->time_s < sim.time_s() - 2.0) break;
    if (it->clash) out.push_back(MakeCollisionAlarm(*it, sim.crane_names()));
  }
  return out;
}

std::vector<CraneLinkStatus> LinkStatus(const CraneLinks& links) {
  std::vector<CraneLinkStatus> status;
  for (int c = 0; c < links.crane_count(); ++c) {
    const CraneDrive& d = links.drive(c);
    status.push_back({static_cast<int8_t>(d.state), static_cast<int8_t>(d.interlock_mask), links.owner(c),
                      d.e_stop_station});
  }
  return status;
}

}  // namespace

nlohmann::json RunRealtime(physics::Simulation* sim, const RealtimeOptions& options, const std::atomic<bool>* stop) {
  const std::string url = transport::ResolveLcmUrl(options.lcm_url);
  lcm::LCM lcm(url);
  if (!lcm.good()) throw std::runtime_error("physics-proc: cannot open LCM at " + url);
  transport::SafeSubscriber subscriber(&lcm);
  CraneLinks links(sim->crane_names(), options.links);
  int64_t commands = 0;
  subscriber.Subscribe<crane_msgs::lcmt_operator_command>(
      transport::kOperatorCommandChannel,
      [&](const crane_msgs::lcmt_operator_command& cmd, const lcm::ReceiveBuffer&) {
        ++commands;
        const LinkVerdict v = links.OnCommand(cmd, WallUs());
        if (v != LinkVerdict::kAccepted && v != LinkVerdict::kIgnoredStale && v != LinkVerdict::kIgnoredUnclaimed) {
          static int64_t logged = 0;
          if (logged++ < 20) {
            std::fprintf(stderr, "physics-proc: command from %s for crane %d rejected: %s\n", cmd.station_id.c_str(),
                         cmd.crane_index, LinkVerdictName(v));
          }
        }
      });

  std::vector<crane_msgs::lcmt_scene_description> scene = MakeSceneDescription(sim->scenario());
  const double dt = sim->dt_s();
  const double scale = std::clamp(options.time_scale, 0.01, 100.0);
  const int64_t world_every = std::max<int64_t>(1, std::llround(scale / (options.world_state_hz * dt)));
  const int64_t max_catch_up = static_cast<int64_t>(options.max_catch_up_steps * std::max(1.0, scale));
  LiftTracker track;
  size_t events_published = 0;
  int64_t overruns = 0, world_states = 0, steps_at_last_rate = 0;
  double rtf = 0.0;
  const int64_t start_us = WallUs();
  int64_t clock_origin_us = start_us, steps_since_origin = 0;
  int64_t next_scene_us = start_us, next_heartbeat_us = start_us, rate_window_us = start_us;
  double supported_since_s = -1.0;
  bool finished = false;

  auto publish_events = [&] {
    for (LinkEvent& e : links.TakeEvents()) {
      std::fprintf(stderr, "physics-proc: %s\n", e.text.c_str());
      crane_msgs::lcmt_alarm a = MakeAlarm(sim->time_s(), e.code, e.alarm ? 2 : 0, static_cast<int8_t>(e.crane), e.text);
      lcm.publish(transport::kEventsChannel, &a);
    }
    const auto& ev = sim->events();
    for (; events_published < ev.size(); ++events_published) {
      if (!ev[events_published].clash) continue;
      crane_msgs::lcmt_alarm a = MakeCollisionAlarm(ev[events_published], sim->crane_names());
      lcm.publish(transport::kEventsChannel, &a);
    }
  };

  while (!(stop && stop->load()) && !finished) {
    // Commands already queued count before the watchdog looks at the links: a physics-proc that
    // was itself delayed must not declare a link lost with the station's commands waiting.
    subscriber.HandleFor(0, 200);
    const int64_t now = WallUs();
    if (options.duration_s > 0 && now - start_us > options.duration_s * 1e6) break;
    links.Tick(now);
    int64_t due = static_cast<int64_t>((now - clock_origin_us) * 1e-6 * scale / dt) - steps_since_origin;
    if (due > max_catch_up) {
      ++overruns;  // fell behind the wall clock: drop the backlog, keep the fixed step
      clock_origin_us = now;
      steps_since_origin = 0;
      due = 1;
    }
    for (int64_t k = 0; k < due; ++k) {
      for (int c = 0; c < sim->crane_count(); ++c) {
        const CraneDrive& d = links.drive(c);
        if (d.tie_requested && !sim->Tie(c)) {
          crane_msgs::lcmt_alarm a = MakeAlarm(sim->time_s(), kAlarmRigging, 1, c, "tie refused: slings do not reach");
          lcm.publish(transport::kEventsChannel, &a);
        }
        if (d.release_requested) sim->Release(c);
        links.TakeRequests(c);
        sim->SetEStop(c, d.e_stop);
        sim->SetHeld(c, d.held);
        sim->SetCommand(c, d.sticks);
      }
      if (!sim->Step()) {
        finished = true;
        std::fprintf(stderr, "physics-proc: %s\n", sim->stop_reason().c_str());
        break;
      }
      ++steps_since_origin;
      Track(*sim, &track);
      if (sim->step_count() % world_every == 0) {
        const auto alarms = ActiveAlarms(*sim, links);
        crane_msgs::lcmt_world_state ws = MakeWorldState(*sim, rtf, sim->stopped() ? 3 : 0, LinkStatus(links), alarms);
        lcm.publish(transport::kWorldStateChannel, &ws);
        ++world_states;
        publish_events();
      }
    }
    // The lift has ended when the load stands (tilt above 80 deg) resting on supports for
    // end_after_set_down_s.
    if (options.end_after_set_down_s >= 0.0) {
      const bool resting = sim->load_supported_fraction() > 0.9 && sim->load_tilt_rad() > 1.4;
      if (resting && supported_since_s < 0) supported_since_s = sim->time_s();
      if (!resting) supported_since_s = -1.0;
      if (resting && sim->time_s() - supported_since_s > options.end_after_set_down_s) finished = true;
    }
    if (now >= next_scene_us) {
      next_scene_us += static_cast<int64_t>(1e6 / options.scene_hz);
      for (auto& chunk : scene) {
        chunk.utime = std::llround(sim->time_s() * 1e6);
        lcm.publish(transport::kSceneDescriptionChannel, &chunk);
      }
    }
    if (now >= next_heartbeat_us) {
      next_heartbeat_us += static_cast<int64_t>(1e6 / options.heartbeat_hz);
      const double window_s = std::max(1e-6, (now - rate_window_us) * 1e-6);
      rtf = (sim->step_count() - steps_at_last_rate) * dt / window_s;
      steps_at_last_rate = sim->step_count();
      rate_window_us = now;
      crane_msgs::lcmt_heartbeat hb;
      hb.utime = now;
      hb.process = "physics-proc";
      hb.station_id = options.station_id;
      hb.crane_index = -1;
      hb.rate_hz = static_cast<float>(rtf / dt);
      hb.rejected_packets = subscriber.rejected_total();
      lcm.publish(transport::kHeartbeatChannel, &hb);
    }
    // Wait for traffic until the next step is due: whole milliseconds in LCM, the rest asleep,
    // so the loop does not spin a core between 1 ms steps.
    const int64_t next_step_us = clock_origin_us + static_cast<int64_t>((steps_since_origin + 1) * dt / scale * 1e6);
    const int64_t wait_us = next_step_us - WallUs();
    if (wait_us >= 1000) {
      subscriber.HandleFor(static_cast<int>(std::min<int64_t>(wait_us / 1000, 5)), 200);
    } else if (wait_us > 0) {
      std::this_thread::sleep_for(std::chrono::microseconds(wait_us));
    }
  }
  // Tell the stations the session is over (run_state 2 finished, 3 stopped by the guard).
  {
    crane_msgs::lcmt_world_state ws = MakeWorldState(*sim, rtf, sim->stopped() ? 3 : 2, LinkStatus(links), {});
    for (int k = 0; k < 3; ++k) lcm.publish(transport::kWorldStateChannel, &ws);
  }
  const double wall_s = (WallUs() - start_us) * 1e-6;
  nlohmann::json j = SessionSummary(*sim, track, wall_s);
  j["mode"] = "realtime";
  j["lcm_url"] = url;
  j["overruns"] = overruns;
  j["time_scale"] = scale;
  j["world_states_published"] = world_states;
  j["commands_received"] = commands;
  j["rejected_packets"] = subscriber.rejected_total();
  j["transport_summary"] = subscriber.Summary();
  j["link_losses"] = links.link_losses();
  j["last_link_loss_detect_s"] = links.last_loss_detect_s();
  j["commands_rejected"] = {{"not_owner", links.rejected(LinkVerdict::kRejectedNotOwner)},
                            {"unclaimed", links.rejected(LinkVerdict::kIgnoredUnclaimed)},
                            {"stale_sequence", links.rejected(LinkVerdict::kIgnoredStale)},
                            {"bad_crane", links.rejected(LinkVerdict::kRejectedBadCrane)}};
  j["lift_ended"] = finished && !sim->stopped();
  return j;
}

}  // namespace rig::physics_proc
