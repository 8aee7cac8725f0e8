// GLSL twin of the per-character mapping step (retarget/method/curve_sampling.h, grid_mapping.h,
// reach.h): sample the ONE stored curve, map the sample through the grid onto the character's
// motion surface, clamp it to the chain's reach. Needs the motion bindings (crowd_bindings.glsl).
#ifndef CROWD_MOTION_GLSL
#define CROWD_MOTION_GLSL
#include "direction_math.glsl"
#include "shared/gpu_types.h"  // the CROWD_* codes

vec3 curve_at_local_time(float local_time) {
  uint count = motion.curve_info.x;
  float first = curve_vertices[0].w;
  float last = curve_vertices[count - 1u].w;
  float t = first + local_time;
  if (motion.timing.z != 0.0 && t >= last) {
    float wrap = motion.timing.w - (last - first);
    float f = wrap > 0.0 ? clamp((t - last) / wrap, 0.0, 1.0) : 1.0;
    return curve_vertices[count - 1u].xyz + (curve_vertices[0].xyz - curve_vertices[count - 1u].xyz) * f;
  }
  // upper_bound: the first vertex whose time is after t.
  uint low = 0u, high = count;
  while (low < high) {
    uint middle = (low + high) / 2u;
    if (t < curve_vertices[middle].w) high = middle; else low = middle + 1u;
  }
  if (low == 0u) return curve_vertices[0].xyz;
  if (low == count) return curve_vertices[count - 1u].xyz;
  vec4 a = curve_vertices[low - 1u];
  vec4 b = curve_vertices[low];
  float f = (t - a.w) / (b.w - a.w);
  return a.xyz + (b.xyz - a.xyz) * f;
}

// C's fmod for a finite x and y > 0 (GLSL's mod floors instead of truncating).
float fmod_c(float x, float y) { return x - y * trunc(x / y); }

// played_time (retarget/method/curve_sampling.h): x the local time after the first vertex, y the
// direction of play (+1, or −1 on a ping-pong's way back).
vec2 played_time(float time) {
  uint count = motion.curve_info.x;
  float length_s = motion.timing.y;
  if (count == 1u || !(length_s > 0.0) || isinf(time) || isnan(time)) return vec2(0.0, 1.0);
  uint mode = motion.curve_info.y;
  float local_time = 0.0;
  float direction = 1.0;
  if (mode == CROWD_PLAYBACK_LOOP) {
    local_time = fmod_c(time, length_s);
    if (local_time < 0.0) local_time += length_s;
  } else if (mode == CROWD_PLAYBACK_PING_PONG) {
    float phase = fmod_c(time, 2.0 * length_s);
    if (phase < 0.0) phase += 2.0 * length_s;
    local_time = phase <= length_s ? phase : 2.0 * length_s - phase;
    direction = phase <= length_s ? 1.0 : -1.0;
  } else {
    local_time = clamp(time, 0.0, length_s);
  }
  return vec2(clamp(local_time, 0.0, length_s), direction);
}

vec3 sample_curve(float time) {
  if (motion.curve_info.x == 1u || !(motion.timing.y > 0.0) || isinf(time) || isnan(time)) return curve_vertices[0].xyz;
  return curve_at_local_time(played_time(time).x);
}

// A motion surface: kind 0 plane (origin), 1 sphere (center, radius); orthonormal u and v.
struct Surface {
  uint kind;
  vec3 origin;
  vec3 center;
  float radius;
  vec3 u;
  vec3 v;
};

vec2 surface_chart(Surface s, vec3 p) {
  if (s.kind == 0u) {
    vec3 d = p - s.origin;
    return vec2(dot(d, s.u), dot(d, s.v));
  }
  if (!(s.radius > 0.0)) return vec2(0.0);
  vec3 d = p - s.center;
  vec3 w = cross(s.u, s.v);
  float x = dot(d, w);
  float y = dot(d, s.u);
  float z = dot(d, s.v);
  return vec2(s.radius * atan2_safe(y, x), s.radius * atan2_safe(z, length(vec2(x, y))));
}

vec3 surface_direction(Surface s, vec2 uv) {
  float lambda = uv.x / s.radius;
  float phi = uv.y / s.radius;
  return cos(phi) * cos(lambda) * cross(s.u, s.v) + cos(phi) * sin(lambda) * s.u + sin(phi) * s.v;
}

vec3 surface_point(Surface s, vec2 uv) {
  if (s.kind == 0u) return s.origin + uv.x * s.u + uv.y * s.v;
  if (!(s.radius > 0.0)) return s.center;
  return s.center + s.radius * surface_direction(s, uv);
}

vec3 surface_normal(Surface s, vec2 uv) {
  if (s.kind == 0u || !(s.radius > 0.0)) return cross(s.u, s.v);
  return surface_direction(s, uv);
}

float signed_height(Surface s, vec3 p) {
  if (s.kind == 0u) return dot(p - s.origin, cross(s.u, s.v));
  return length(p - s.center) - s.radius;
}

const float kOnGridLineTolerance = 1e-4;  // retarget/method/grid_mapping.h

bool snap_to_border(inout float fraction) {
  if (abs(fraction) <= kOnGridLineTolerance) { fraction = 0.0; return true; }
  if (abs(fraction - 1.0) <= kOnGridLineTolerance) { fraction = 1.0; return true; }
  return false;
}

// map_point (retarget/method/grid_mapping.cpp): the paper's cases (a) node, (b) grid line, (c) cell,
// which `mapping_case` reports (0, 1, 2). `cells`: the grids' columns and rows.
vec3 map_point(Surface source, vec4 source_grid, uvec2 cells_count, Surface target, vec4 target_grid,
               float height_scale, vec3 p, out uint mapping_case) {
  vec2 o = surface_chart(source, p);
  vec2 source_origin = source_grid.xy, source_cell = source_grid.zw;
  vec2 target_origin = target_grid.xy, target_cell = target_grid.zw;
  vec2 cells = (o - source_origin) / source_cell;
  float i = clamp(floor(cells.x), 0.0, float(cells_count.x - 1u));
  float j = clamp(floor(cells.y), 0.0, float(cells_count.y - 1u));
  vec2 a = source_origin + vec2(i, j) * source_cell;
  vec2 f = a + source_cell;
  vec2 a1 = target_origin + vec2(i, j) * target_cell;
  vec2 f1 = a1 + target_cell;
  float along_u = (o.x - a.x) / (f.x - a.x);
  float along_v = (o.y - a.y) / (f.y - a.y);
  bool on_v_line = snap_to_border(along_u);
  bool on_u_line = snap_to_border(along_v);
  vec2 o1;
  if (on_v_line && on_u_line) {
    mapping_case = 0u;
    o1 = a1 + vec2(along_u, along_v) * target_cell;
  } else if (on_v_line) {
    mapping_case = 1u;
    o1 = vec2(a1.x + along_u * target_cell.x, a1.y + along_v * (f1.y - a1.y));
  } else if (on_u_line) {
    mapping_case = 1u;
    o1 = vec2(a1.x + along_u * (f1.x - a1.x), a1.y + along_v * target_cell.y);
  } else {
    mapping_case = 2u;
    float b1 = a1.y + along_v * (f1.y - a1.y);
    float e1 = a1.y + along_v * (f1.y - a1.y);
    float v0 = 0.5 * (b1 + e1);
    o1 = vec2(a1.x + along_u * (f1.x - a1.x), v0);
  }
  float height = height_scale * signed_height(source, p);
  if (target.kind == 0u || !(target.radius > 0.0)) return surface_point(target, o1) + height * surface_normal(target, o1);
  // On a sphere the point and the normal share one direction: its trigonometry once, not twice.
  vec3 direction = surface_direction(target, o1);
  return target.center + target.radius * direction + height * direction;
}

// One drive's mapping: the (mirrored) curve's surface and this kind's source grid onto the
// character's target.
struct Mapping {
  Surface source;
  vec4 source_grid;
  uvec2 cells;
  Surface target;
  vec4 target_grid;
  float height_scale;
  bool mirrored;  // the drive follows the mirrored curve: x → −x before mapping
};

// A point of the stored curve (as stored, not mirrored) mapped onto the drive's target.
vec3 map_curve_point(Mapping m, vec3 p, out uint mapping_case) {
  if (m.mirrored) p.x = -p.x;
  return map_point(m.source, m.source_grid, m.cells, m.target, m.target_grid, m.height_scale, p, mapping_case);
}

vec3 map_curve_point(Mapping m, vec3 p) {
  uint ignored;
  return map_curve_point(m, p, ignored);
}

// The unit direction in the plane of the axis and `direction`, `angle` from the axis
// (retarget/method/reach.cpp; the fallback direction is straight down).
vec3 at_reach_angle(vec3 direction, vec3 axis, float angle) {
  vec3 side = direction - axis * dot(axis, direction);
  if (length(side) < 1e-12) side = vec3(0.0, -1.0, 0.0) - axis * dot(axis, vec3(0.0, -1.0, 0.0));
  if (length(side) < 1e-12) side = any_perpendicular(axis);
  return axis * cos(angle) + normalize(side) * sin(angle);
}

// within_reach (retarget/method/reach.h) about the origin of the chain-root frame: reach x min, y max
// distance, z the largest and w the least angle from unit `axis`.
bool within_reach(vec3 p, vec4 reach, vec3 axis) {
  float distance = length(p);
  if (distance > reach.y * (1.0 + 1e-6) || distance < reach.x * (1.0 - 1e-6)) return false;
  if (!(reach.z < 3.14159265 || reach.w > 0.0)) return true;
  float angle = angle_between(distance > 0.0 ? p / distance : vec3(0.0, -1.0, 0.0), axis);
  return angle <= reach.z + 1e-6 && angle >= reach.w - 1e-6;
}

// clamp_to_reach (retarget/method/reach.h) about the origin of the chain-root frame.
bool clamp_to_reach(inout vec3 p, vec4 reach, vec3 axis) {
  float distance = length(p);
  vec3 direction = distance > 0.0 ? p / distance : vec3(0.0, -1.0, 0.0);
  bool moved = false;
  if (reach.z < 3.14159265 || reach.w > 0.0) {
    float angle = angle_between(direction, axis);
    if (angle > reach.z + 1e-6) {
      direction = at_reach_angle(direction, axis, reach.z);
      moved = true;
    } else if (angle < reach.w - 1e-6) {
      direction = at_reach_angle(direction, axis, reach.w);
      moved = true;
    }
  }
  float bound = distance;
  if (distance > reach.y * (1.0 + 1e-6)) {
    bound = reach.y;
    moved = true;
  } else if (distance < reach.x * (1.0 - 1e-6)) {
    bound = reach.x;
    moved = true;
  }
  if (moved) p = bound * direction;
  return moved;
}

// drop_unreachable (retarget/method/reach_drop.h): the last reachable target behind the mapped point,
// walking back along the played curve. Returns the target; `dropped` when it is one held behind,
// `clamped` when nothing on the curve was reachable and the point was clamped instead.
float knot_time(uint i) {
  uint count = motion.curve_info.x;
  return i < count ? curve_vertices[i].w - curve_vertices[0].w : motion.timing.w;
}

// The nearest knot strictly before (direction +1) or after (−1) `local`, or −1.
int knot_behind(float local, float direction) {
  int count = int(motion.curve_info.x) + (motion.timing.z != 0.0 ? 1 : 0);
  int low = 0, high = count;
  while (low < high) {
    int middle = (low + high) / 2;
    float t = knot_time(uint(middle));
    bool before = direction > 0.0 ? t < local : t <= local;
    if (before) low = middle + 1; else high = middle;
  }
  if (direction > 0.0) return low - 1;
  return low < count ? low : -1;
}

// `mapped`: the mapped point at `time` (curve time), already computed by the caller.
vec3 drop_unreachable(Mapping m, vec4 reach, vec3 axis, float time, vec3 mapped, out bool dropped, out bool clamped) {
  dropped = false;
  clamped = false;
  if (within_reach(mapped, reach, axis)) return mapped;
  vec2 played = played_time(time);
  float local = played.x;
  float direction = played.y;
  float length_s = motion.timing.y;
  float budget = length_s;
  bool closed = motion.timing.z != 0.0;
  uint mode = motion.curve_info.y;
  int steps = 2 * (int(motion.curve_info.x) + (closed ? 1 : 0)) + 4;  // as retarget/method/reach_drop.cpp
  for (int step = 0; step < steps && budget > 0.0; ++step) {
    int k = knot_behind(local, direction);
    if (k < 0) {
      if (mode == CROWD_PLAYBACK_CLAMP) break;
      if (mode == CROWD_PLAYBACK_PING_PONG) {
        direction = -direction;
        continue;
      }
      local = length_s;
      if (!closed) {
        vec3 end = map_curve_point(m, curve_at_local_time(local));
        if (within_reach(end, reach, axis)) {
          dropped = true;
          return end;
        }
      }
      continue;
    }
    float next = knot_time(uint(k));
    if (abs(next - local) > budget) next = local - direction * budget;
    budget -= abs(next - local);
    float outside = local;
    for (int s = 1; s <= 8; ++s) {  // retarget/method/reach_drop.h kDropSubsteps
      float at = local + (next - local) * (float(s) / 8.0);
      if (!within_reach(map_curve_point(m, curve_at_local_time(at)), reach, axis)) {
        outside = at;
        continue;
      }
      float inside = at;
      for (int b = 0; b < 20; ++b) {  // retarget/method/reach_drop.h kDropBisections
        float middle = 0.5 * (inside + outside);
        if (within_reach(map_curve_point(m, curve_at_local_time(middle)), reach, axis)) inside = middle; else outside = middle;
      }
      dropped = true;
      return map_curve_point(m, curve_at_local_time(inside));
    }
    local = next;
  }
  clamped = true;
  vec3 p = mapped;
  clamp_to_reach(p, reach, axis);
  return p;
}

#endif
