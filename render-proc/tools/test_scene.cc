#include "tools/test_scene.h"

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <regex>

namespace rig::render::testlog {
namespace {

using Eigen::Vector3d;

struct CraneSpec {
  const char* name;
  Vector3d base_m;
  double heading_rad;
  double d1_m, a2_m, boom_length_m, track_length_m, track_gauge_m;
  Vector3d hook_size_m;
  double spreader_length_m, sling_length_m;
};

const CraneSpec kCranes[2] = {
    {"main", Vector3d(29, 0, 0), M_PI, 3.0, 1.5, 60.0, 10.0, 8.0, Vector3d(1.0, 0.8, 1.6), 6.0, 4.0},
    {"tail", Vector3d(-27, 0, 0), 0.0, 3.0, 1.5, 40.0, 8.0, 6.0, Vector3d(0.8, 0.6, 1.2), 0.0, 3.0},
};
constexpr double kLoadLength_m = 30.0;
constexpr double kLoadDiameter_m = 4.5;
const Vector3d kLyingCentre_m(8.0, -10.0, 3.25);    // on the saddles, axis along +x
const Vector3d kStandingCentre_m(15.0, 0.0, 16.5);  // on the foundation, axis vertical
constexpr double kStandUpTime_s = 4.0;

void Set3(double* out, const Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out[i] = v[i];
  }
}
void Set3(float* out, const Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out[i] = static_cast<float>(v[i]);
  }
}
void SetQuat(float* out, const Eigen::Quaterniond& q) {
  out[0] = static_cast<float>(q.w());
  out[1] = static_cast<float>(q.x());
  out[2] = static_cast<float>(q.y());
  out[3] = static_cast<float>(q.z());
}

crane_msgs::lcmt_body_pose Body(int id, int kind, int crane, const Vector3d& p, const Eigen::Quaterniond& q) {
  crane_msgs::lcmt_body_pose b;
  b.id = static_cast<int16_t>(id);
  b.kind = static_cast<int8_t>(kind);
  b.crane_index = static_cast<int8_t>(crane);
  Set3(b.position_m, p);
  SetQuat(b.quaternion_wxyz, q);
  return b;
}

// Crane state with the boom tip right above `hook_m` (Eq. 2 solved for slew and luff).
crane_msgs::lcmt_crane_state CraneOver(int index, const Vector3d& hook_m, double t_s) {
  const CraneSpec& c = kCranes[index];
  crane_msgs::lcmt_crane_state s{};
  s.utime = static_cast<int64_t>(std::llround(t_s * 1e6));
  s.name = c.name;
  s.crane_index = static_cast<int8_t>(index);
  Vector3d to_hook = hook_m - c.base_m;
  to_hook.z() = 0.0;
  const double radius = std::max(4.0, to_hook.norm());
  const Vector3d dir = to_hook.norm() > 1e-6 ? Vector3d(to_hook / to_hook.norm()) : Vector3d(1, 0, 0);
  // Eq. 2: tip = base + (a2 - s3 d4) (c12, s12) + (0, 0, d1 + c3 d4), so the boom points
  // along -(c12, s12) once s3 d4 > a2.
  const double s3 = std::min(0.98, (radius + c.a2_m) / c.boom_length_m);
  const double c3 = std::sqrt(1.0 - s3 * s3);
  const double theta12 = std::atan2(-dir.y(), -dir.x());
  s.slew_rad = std::remainder(theta12 - c.heading_rad, 2.0 * M_PI);
  s.luff_rad = std::asin(s3);
  const Vector3d tip = c.base_m + dir * (s3 * c.boom_length_m - c.a2_m) + Vector3d(0, 0, c.d1_m + c3 * c.boom_length_m);
  s.rope_length_m = tip.z() - (hook_m.z() + 0.5 * c.hook_size_m.z());
  Set3(s.base_world_m, c.base_m);
  s.heading_rad = c.heading_rad;
  Set3(s.boom_tip_world_m, tip);
  s.boom_angle_rad = M_PI_2 - s.luff_rad;
  s.working_radius_m = s3 * c.boom_length_m - c.a2_m;
  Set3(s.hook_world_m, hook_m);
  s.hook_load_n = 6.0e5;
  s.rated_capacity_n = 1.0e6;
  s.capacity_pct = 60.0;
  s.lmi_rated = true;
  s.tandem_ok = true;
  return s;
}

void AddRope(const crane_msgs::lcmt_crane_state& crane, const Vector3d& hook_top, int first_id, double t_s,
             std::vector<crane_msgs::lcmt_body_pose>* bodies) {
  const Vector3d tip(crane.boom_tip_world_m[0], crane.boom_tip_world_m[1], crane.boom_tip_world_m[2]);
  constexpr int kPieces = 10;
  for (int i = 0; i < kPieces; ++i) {
    const double f = (i + 0.5) / kPieces;
    // A slight pendulum sway, largest mid-rope, so that interpolation has something to show.
    const Vector3d sway(0.3 * std::sin(2.0 * t_s + crane.crane_index) * std::sin(M_PI * f), 0, 0);
    bodies->push_back(
        Body(first_id + i, 0, crane.crane_index, tip + (hook_top - tip) * f + sway, Eigen::Quaterniond::Identity()));
  }
}

crane_msgs::lcmt_alarm Alarm(double t_s, int code, int crane, const std::string& a, const std::string& b,
                             const std::string& text) {
  crane_msgs::lcmt_alarm alarm{};
  alarm.utime = static_cast<int64_t>(std::llround(t_s * 1e6));
  alarm.code = static_cast<int8_t>(code);
  alarm.severity = 2;
  alarm.crane_index = static_cast<int8_t>(crane);
  alarm.object_a = a;
  alarm.object_b = b;
  alarm.text = text;
  return alarm;
}

crane_msgs::lcmt_clearance Clearance(const std::string& part, int crane, const std::string& nearest, double distance_m,
                                     int level, const Vector3d& on_part_m) {
  crane_msgs::lcmt_clearance c{};
  c.part = part;
  c.crane_index = static_cast<int8_t>(crane);
  c.nearest = nearest;
  c.nearest_kind = nearest.empty() ? 0 : 1;
  c.distance_m = distance_m;
  Set3(c.point_part_m, on_part_m);
  Set3(c.point_nearest_m, on_part_m + Vector3d(distance_m, 0, 0));
  c.level = static_cast<int8_t>(level);
  return c;
}

Vector3d Hook(const crane_msgs::lcmt_crane_state& c) {
  return Vector3d(c.hook_world_m[0], c.hook_world_m[1], c.hook_world_m[2]);
}

}  // namespace

int FrameCapacity(const FrameParams& p) {
  const int nx = p.bays_x, ny = p.bays_y;
  return ((nx + 1) * (ny + 1) + nx * (ny + 1) + ny * (nx + 1)) * p.storeys;
}

std::vector<crane_msgs::lcmt_steel_element> GenerateFrame(const FrameParams& p) {
  const int capacity = FrameCapacity(p);
  const int count = p.element_count > 0 ? std::min(p.element_count, capacity) : capacity;
  std::vector<crane_msgs::lcmt_steel_element> out;
  out.reserve(static_cast<size_t>(count));
  auto node = [&](int i, int j, double z) {
    return Vector3d(p.origin_m[0] + i * p.bay_x_m, p.origin_m[1] + j * p.bay_y_m, p.origin_m[2] + z);
  };
  auto add = [&](int kind, const Vector3d& a, const Vector3d& b, double depth, double width) {
    if (static_cast<int>(out.size()) >= count) {
      return false;
    }
    crane_msgs::lcmt_steel_element e{};
    e.id = static_cast<int32_t>(out.size());
    e.kind = static_cast<int8_t>(kind);
    Set3(e.start_m, a);
    Set3(e.end_m, b);
    e.depth_m = static_cast<float>(depth);
    e.width_m = static_cast<float>(width);
    out.push_back(e);
    return true;
  };
  for (int storey = 0; storey < p.storeys; ++storey) {
    const double base = storey * p.storey_height_m, top = base + p.storey_height_m;
    const double beam_z = top - 0.5 * p.beam_depth_m;  // top flange flush with the column tops
    for (int j = 0; j <= p.bays_y; ++j) {
      for (int i = 0; i <= p.bays_x; ++i) {
        if (!add(0, node(i, j, base), node(i, j, top), p.column_depth_m, p.column_width_m)) {
          return out;
        }
      }
    }
    for (int j = 0; j <= p.bays_y; ++j) {
      for (int i = 0; i < p.bays_x; ++i) {
        if (!add(1, node(i, j, beam_z), node(i + 1, j, beam_z), p.beam_depth_m, p.beam_width_m)) {
          return out;
        }
      }
    }
    for (int i = 0; i <= p.bays_x; ++i) {
      for (int j = 0; j < p.bays_y; ++j) {
        if (!add(1, node(i, j, beam_z), node(i, j + 1, beam_z), p.beam_depth_m, p.beam_width_m)) {
          return out;
        }
      }
    }
  }
  return out;
}

bool ReadFrameParamsFromYaml(const std::string& path, FrameParams* p, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = "cannot read scene file '" + path + "'";
    return false;
  }
  const std::regex line_re(R"(^\s*([A-Za-z_]+)\s*:\s*([^#\s]+))");
  // "origin_m: [x, y, z]" and "column: {depth_m: d, width_m: w}" on one line each.
  const std::regex vector_re(R"(^\s*origin_m\s*:\s*\[\s*([-+.0-9eE]+)\s*,\s*([-+.0-9eE]+)\s*,\s*([-+.0-9eE]+)\s*\])");
  const std::regex section_re(
      R"(^\s*(column|beam)\s*:\s*\{\s*depth_m\s*:\s*([-+.0-9eE]+)\s*,\s*width_m\s*:\s*([-+.0-9eE]+)\s*\})");
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::smatch m;
    if (std::regex_search(line, m, vector_re)) {
      for (int i = 0; i < 3; ++i) {
        p->origin_m[i] = std::strtod(m[i + 1].str().c_str(), nullptr);
      }
      continue;
    }
    if (std::regex_search(line, m, section_re)) {
      const double depth = std::strtod(m[2].str().c_str(), nullptr);
      const double width = std::strtod(m[3].str().c_str(), nullptr);
      if (m[1] == "column") {
        p->column_depth_m = depth;
        p->column_width_m = width;
      } else {
        p->beam_depth_m = depth;
        p->beam_width_m = width;
      }
      continue;
    }
    if (!std::regex_search(line, m, line_re)) {
      continue;
    }
    const std::string key = m[1], value = m[2];
    int* int_field = key == "bays_x"          ? &p->bays_x
                     : key == "bays_y"        ? &p->bays_y
                     : key == "storeys"       ? &p->storeys
                     : key == "element_count" ? &p->element_count
                                              : nullptr;
    double* double_field = key == "bay_x_m"           ? &p->bay_x_m
                           : key == "bay_y_m"         ? &p->bay_y_m
                           : key == "storey_height_m" ? &p->storey_height_m
                                                      : nullptr;
    if (!int_field && !double_field) {
      continue;
    }
    char* end = nullptr;
    const double number = std::strtod(value.c_str(), &end);
    if (!end || *end != '\0' || !std::isfinite(number)) {
      *error = path + ":" + std::to_string(line_number) + ": " + key + " = '" + value + "' is not a number";
      return false;
    }
    if (int_field) {
      *int_field = static_cast<int>(number);
    }
    if (double_field) {
      *double_field = number;
    }
  }
  return true;
}

std::vector<crane_msgs::lcmt_scene_description> MakeSceneChunks(
    const std::vector<crane_msgs::lcmt_steel_element>& elements, int per_chunk) {
  crane_msgs::lcmt_scene_description header{};
  // FNV-1a over the element count and crane names: stable for a given scene.
  uint64_t hash = 1469598103934665603ull;
  auto mix = [&](uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      hash ^= (v >> (8 * i)) & 0xFF;
      hash *= 1099511628211ull;
    }
  };
  mix(elements.size());
  if (!elements.empty()) {
    mix(static_cast<uint64_t>(elements.back().end_m[2] * 1000.0f));
  }
  header.scene_hash = static_cast<int64_t>(hash >> 1);
  header.total_elements = static_cast<int32_t>(elements.size());
  header.num_cranes = 2;
  for (const CraneSpec& c : kCranes) {
    crane_msgs::lcmt_crane_geometry g{};
    g.name = c.name;
    Set3(g.base_world_m, c.base_m);
    g.heading_rad = c.heading_rad;
    g.d1_m = c.d1_m;
    g.a2_m = c.a2_m;
    g.d3_m = 0.0;
    g.boom_length_m = c.boom_length_m;
    g.track_length_m = c.track_length_m;
    g.track_gauge_m = c.track_gauge_m;
    Set3(g.hook_block_size_m, c.hook_size_m);
    g.spreader_length_m = c.spreader_length_m;
    g.sling_length_m = c.sling_length_m;
    header.cranes.push_back(g);
  }
  header.load_length_m = kLoadLength_m;
  header.load_diameter_m = kLoadDiameter_m;
  Set3(header.foundation_world_m, Vector3d(15.0, 0.0, 1.5));  // top centre
  Set3(header.foundation_size_m, Vector3d(8.0, 8.0, 1.5));
  header.num_saddles = 2;
  for (double x : {0.0, 16.0}) {
    header.saddle_center_world_m.push_back({x, kLyingCentre_m.y(), 0.5});
    header.saddle_size_m.push_back({1.5, 5.0, 1.0});
  }
  const int count = static_cast<int>(elements.size());
  const int chunks = std::max(1, (count + per_chunk - 1) / per_chunk);
  header.chunk_count = chunks;
  std::vector<crane_msgs::lcmt_scene_description> out;
  for (int k = 0; k < chunks; ++k) {
    crane_msgs::lcmt_scene_description chunk = header;
    chunk.chunk_index = k;
    const int begin = k * per_chunk, end = std::min(count, begin + per_chunk);
    chunk.elements.assign(elements.begin() + begin, elements.begin() + end);
    chunk.num_elements = end - begin;
    out.push_back(std::move(chunk));
  }
  return out;
}

crane_msgs::lcmt_world_state MakeWorldState(double t_s, int64_t step, bool alarms) {
  crane_msgs::lcmt_world_state w{};
  w.utime = static_cast<int64_t>(std::llround(t_s * 1e6));
  w.step = step;
  w.real_time_factor = 1.0;
  w.run_state = 0;
  const bool standing = t_s >= kStandUpTime_s;
  const double half = 0.5 * kLoadLength_m, r = 0.5 * kLoadDiameter_m;
  // Load frame: z along the vessel axis from the tail (bottom) to the top.
  Eigen::Quaterniond load_q = Eigen::Quaterniond::Identity();
  Vector3d load_c = kStandingCentre_m;
  if (!standing) {
    load_q = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI_2, Vector3d::UnitY()));  // z -> +x
    load_c = kLyingCentre_m + Vector3d(0, 0, 0.6 * t_s);                        // lifted off the saddles
  }
  const Vector3d axis = load_q * Vector3d::UnitZ();
  const Vector3d top = load_c + axis * half, tail_end = load_c - axis * half;
  // Main crane: spreader above the top lugs.
  const Vector3d main_hook = top + Vector3d(0, 0, (standing ? 0.0 : r) + kCranes[0].sling_length_m + 1.6);
  const Vector3d tail_hook =
      standing ? Vector3d(-10.0, -8.0, 12.0) : tail_end + Vector3d(0, 0, r + kCranes[1].sling_length_m + 0.6);
  crane_msgs::lcmt_crane_state main = CraneOver(0, main_hook, t_s);
  crane_msgs::lcmt_crane_state tail = CraneOver(1, tail_hook, t_s);
  main.rigging_attached = 2;
  tail.rigging_attached = standing ? 0 : 1;
  if (alarms && t_s >= 3.0 && t_s < 3.6) {
    main.lmi_state = 2;
    main.capacity_pct = 104.0;
  }
  w.cranes = {main, tail};
  w.num_cranes = 2;

  const Eigen::Quaterniond bar_q(Eigen::AngleAxisd(M_PI_2, Vector3d::UnitZ()));  // bar along y
  AddRope(main, main_hook + Vector3d(0, 0, 0.8), 0, t_s, &w.bodies);
  w.bodies.push_back(Body(10, 1, 0, main_hook, Eigen::Quaterniond::Identity()));
  w.bodies.push_back(Body(11, 2, 0, main_hook - Vector3d(0, 0, 1.3), bar_q));
  AddRope(tail, tail_hook + Vector3d(0, 0, 0.6), 12, t_s, &w.bodies);
  w.bodies.push_back(Body(22, 1, 1, tail_hook, Eigen::Quaterniond::Identity()));
  w.bodies.push_back(Body(23, 3, -1, load_c, load_q));
  w.num_bodies = static_cast<int16_t>(w.bodies.size());
  w.load_tilt_rad = standing ? M_PI_2 : 0.0;
  Set3(w.load_cog_world_m, load_c);
  if (alarms && t_s >= 2.0 && t_s < 3.0) {
    w.alarms.push_back(Alarm(t_s, 4, 1, "tail/hook", "steel/5", "tail hook touches steel 5"));
    w.alarms.push_back(Alarm(t_s, 4, 1, "tail/rope", "steel/6", "tail rope touches steel 6"));
  }
  w.num_alarms = static_cast<int8_t>(w.alarms.size());
  return w;
}

void AddClearances(crane_msgs::lcmt_world_state* w) {
  constexpr double kWatch_m = 25.0;  // nothing nearer: the watch distance, nearest empty
  const Vector3d load(w->load_cog_world_m[0], w->load_cog_world_m[1], w->load_cog_world_m[2]);
  w->clearances.push_back(Clearance("load", -1, "steel/12 (column)", 8.0, 0, load));
  for (const auto& c : w->cranes) {
    const std::string name = c.name;
    const Vector3d hook = Hook(c);
    const bool main = c.crane_index == 0;
    w->clearances.push_back(
        Clearance(name + "/hook", c.crane_index, main ? "steel/5 (column)" : "", main ? 6.5 : kWatch_m, 0, hook));
    w->clearances.push_back(Clearance(name + "/rope", c.crane_index, "", kWatch_m, 0, hook + Vector3d(0, 0, 3)));
    w->clearances.push_back(Clearance(name + "/boom", c.crane_index, main ? "" : "steel/40 (beam)",
                                      main ? kWatch_m : 2.0, main ? 0 : 1, hook + Vector3d(0, 0, 10)));
  }
  w->num_clearances = static_cast<int8_t>(w->clearances.size());
}

}  // namespace rig::render::testlog
