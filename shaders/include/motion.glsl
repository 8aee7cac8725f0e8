// GLSL twin of the per-character mapping step (retarget/curve_sampling.h, grid_mapping.h,
// reach.h): sample the ONE stored curve, map the sample through the grid onto the character's
// motion surface, clamp it to the chain's reach. Needs the motion bindings (crowd_bindings.glsl).
#ifndef CROWD_MOTION_GLSL
#define CROWD_MOTION_GLSL
#include "direction_math.glsl"

#define CROWD_PLAYBACK_LOOP 1u
#define CROWD_PLAYBACK_PING_PONG 2u
#define CROWD_PLAYBACK_CLAMP 3u

vec3 curve_at_local_time(float local_time) {
  uint count = motion.grid_cells.z;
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

vec3 sample_curve(float time) {
  uint count = motion.grid_cells.z;
  float length_s = motion.timing.y;
  if (count == 1u || !(length_s > 0.0) || isinf(time) || isnan(time)) return curve_vertices[0].xyz;
  uint mode = motion.grid_cells.w;
  float local_time = 0.0;
  if (mode == CROWD_PLAYBACK_LOOP) {
    local_time = fmod_c(time, length_s);
    if (local_time < 0.0) local_time += length_s;
  } else if (mode == CROWD_PLAYBACK_PING_PONG) {
    float phase = fmod_c(time, 2.0 * length_s);
    if (phase < 0.0) phase += 2.0 * length_s;
    local_time = phase <= length_s ? phase : 2.0 * length_s - phase;
  } else {
    local_time = clamp(time, 0.0, length_s);
  }
  return curve_at_local_time(clamp(local_time, 0.0, length_s));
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

const float kOnGridLineTolerance = 1e-6;

bool snap_to_border(inout float fraction) {
  if (abs(fraction) <= kOnGridLineTolerance) { fraction = 0.0; return true; }
  if (abs(fraction - 1.0) <= kOnGridLineTolerance) { fraction = 1.0; return true; }
  return false;
}

// map_point (retarget/grid_mapping.cpp): the paper's cases (a) node, (b) grid line, (c) cell.
vec3 map_point(Surface source, vec4 source_grid, Surface target, vec4 target_grid, float height_scale, vec3 p) {
  vec2 o = surface_chart(source, p);
  vec2 source_origin = source_grid.xy, source_cell = source_grid.zw;
  vec2 target_origin = target_grid.xy, target_cell = target_grid.zw;
  vec2 cells = (o - source_origin) / source_cell;
  float i = clamp(floor(cells.x), 0.0, float(motion.grid_cells.x - 1u));
  float j = clamp(floor(cells.y), 0.0, float(motion.grid_cells.y - 1u));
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
    o1 = a1 + vec2(along_u, along_v) * target_cell;
  } else if (on_v_line) {
    o1 = vec2(a1.x + along_u * target_cell.x, a1.y + along_v * (f1.y - a1.y));
  } else if (on_u_line) {
    o1 = vec2(a1.x + along_u * (f1.x - a1.x), a1.y + along_v * target_cell.y);
  } else {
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

// The unit direction in the plane of the axis and `direction`, `angle` from the axis
// (retarget/reach.cpp; the fallback direction is straight down).
vec3 at_reach_angle(vec3 direction, vec3 axis, float angle) {
  vec3 side = direction - axis * dot(axis, direction);
  if (length(side) < 1e-12) side = vec3(0.0, -1.0, 0.0) - axis * dot(axis, vec3(0.0, -1.0, 0.0));
  if (length(side) < 1e-12) side = any_perpendicular(axis);
  return axis * cos(angle) + normalize(side) * sin(angle);
}

// clamp_to_reach (retarget/reach.h) about the origin of the chain-root frame: reach x min, y max
// distance, z the largest and w the least angle from unit `axis`.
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

#endif
