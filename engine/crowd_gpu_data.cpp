#include "engine/crowd_gpu_data.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/packing.hpp>

#include "engine/skinned_meshes.h"
#include "retarget/method/curve_sampling.h"
#include "retarget/ik/ik_two_bone.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/skeleton_geometry.h"

namespace crowd::engine {
namespace {


// The GPU reports IkStatus by its value (DriveResultGpu::status).
static_assert(static_cast<std::uint32_t>(retarget::IkStatus::Reached) == CROWD_IK_REACHED &&
                  static_cast<std::uint32_t>(retarget::IkStatus::OutOfReach) == CROWD_IK_OUT_OF_REACH &&
                  static_cast<std::uint32_t>(retarget::IkStatus::Limited) == CROWD_IK_LIMITED &&
                  static_cast<std::uint32_t>(retarget::IkStatus::IterationCap) == CROWD_IK_ITERATION_CAP,
              "IkStatus and the CROWD_IK_* codes of shaders/shared/gpu_types.h must agree");

std::uint32_t pack_color(glm::vec3 linear_rgb) {
  return glm::packUnorm4x8(glm::vec4(glm::clamp(linear_rgb, 0.0f, 1.0f), 1.0f));
}

std::uint32_t limit_kind(retarget::LimitKind kind) {
  switch (kind) {
    case retarget::LimitKind::Hinge: return CROWD_LIMIT_HINGE;
    case retarget::LimitKind::Cone: return CROWD_LIMIT_CONE;
    case retarget::LimitKind::None: break;
  }
  return CROWD_LIMIT_NONE;
}

gpu::SurfaceGpu pack_surface(const retarget::MotionSurface& s) {
  gpu::SurfaceGpu g{};
  g.origin = glm::vec4(s.origin, s.kind == retarget::SurfaceKind::Sphere ? 1.0f : 0.0f);
  g.center = glm::vec4(s.center, s.radius);
  g.u_axis = glm::vec4(s.u_axis, 0.0f);
  g.v_axis = glm::vec4(s.v_axis, 0.0f);
  return g;
}

// (u0, v0, Δu, Δv): the cell size is GridMapping's own.
glm::vec4 pack_grid(const retarget::SourceGrid& grid) {
  return {grid.u0, grid.v0, retarget::cell_size(grid)};
}

// The skeleton table, the kinds and their chains.
void pack_kinds(const retarget::Scene& scene, const retarget::CrowdMotion& motion, CrowdGpuData& data) {
  const auto& spec = scene.characters;
  std::uint32_t mesh_kinds = 0;
  for (std::size_t k = 0; k < spec.kinds.size(); ++k) {
    const auto& kind = spec.kinds[k];
    const auto& skeleton = kind.skeleton;
    const auto drives = motion.drives(static_cast<int>(k));
    if (skeleton.joints.size() > CROWD_MAX_JOINTS)
      throw retarget::InputError("kind \"" + kind.name + "\": " + std::to_string(skeleton.joints.size()) +
                                 " joints, more than the GPU crowd's " + std::to_string(CROWD_MAX_JOINTS));
    gpu::KindGpu g{};
    const auto first = static_cast<std::uint32_t>(data.skeleton.size());
    const std::vector<bool> kept = retarget::coarse_level_joints(skeleton, drives);
    std::uint32_t coarse_bones = 0;
    for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
      const auto& joint = skeleton.joints[j];
      gpu::SkeletonJoint s{};
      s.rest_offset = joint.rest_offset;
      s.radius = joint.radius;
      s.parent = joint.parent;
      s.color_rgba8 = joint.color ? pack_color(*joint.color) : 0u;
      s.sphere_color_rgba8 = joint.sphere_color ? pack_color(*joint.sphere_color) : 0u;
      s.sphere_radius = skeleton.joint_sphere_radius(static_cast<int>(j));
      s.limit_axis = joint.limit.axis;
      s.limit_kind = limit_kind(joint.limit.kind);
      s.limit_min = joint.limit.min_angle;
      s.limit_max = joint.limit.max_angle;
      s.lod_bone = j > 0 && kept[j] ? 1u : 0u;
      int coarse_parent = joint.parent;
      while (coarse_parent > 0 && !kept[static_cast<std::size_t>(coarse_parent)])
        coarse_parent = skeleton.joints[static_cast<std::size_t>(coarse_parent)].parent;
      s.coarse_parent = coarse_parent;
      coarse_bones += s.lod_bone;
      data.skeleton.push_back(s);
    }
    // The root has no bone ending at it: its first child's bone draws its sphere.
    for (std::size_t j = 1; j < skeleton.joints.size(); ++j)
      if (skeleton.joints[j].parent == 0) {
        data.skeleton[first + j].draws_parent_sphere = 1;
        break;
      }
    g.joints = glm::uvec4(first, skeleton.joints.size(), drives.size(), coarse_bones);
    const retarget::Silhouette silhouette = retarget::rest_silhouette(skeleton);
    g.silhouette = glm::vec4(silhouette.bottom, silhouette.top, silhouette.radius, 0.0f);
    for (int d = 0; d < static_cast<int>(drives.size()); ++d) {
      const auto& chain = skeleton.chains[static_cast<std::size_t>(drives[static_cast<std::size_t>(d)].chain)];
      const std::size_t bones = chain.joints.size() - 1;
      if (bones > CROWD_MAX_CHAIN_BONES)
        throw retarget::InputError("kind \"" + kind.name + "\": chain \"" + chain.name + "\" has " +
                                   std::to_string(bones) + " bones, more than the GPU crowd's " +
                                   std::to_string(CROWD_MAX_CHAIN_BONES));
      const auto chain_first = static_cast<std::uint32_t>(data.chain_joints.size());
      for (const int j : chain.joints) data.chain_joints.push_back(static_cast<std::uint32_t>(j));
      const bool two_bone = scene.motion.solver == retarget::ChainSolver::Auto &&
                            retarget::solves_two_bone(retarget::make_chain_rig(skeleton, chain).view());
      gpu::KindDriveGpu& out = g.drives[d];
      out.chain_first = chain_first;
      out.chain_bones = static_cast<std::uint32_t>(bones);
      out.solver = two_bone ? CROWD_SOLVER_TWO_BONE : CROWD_SOLVER_FABRIK;
      out.mirrored = drives[static_cast<std::size_t>(d)].mirrored ? CROWD_DRIVE_MIRRORED : 0u;
      out.pole = glm::vec4(chain.pole.value_or(glm::vec3(0.0f, 0.0f, 1.0f)), 0.0f);
      if (scene.motion.enabled) {
        // The curve meshed with this kind's target cells (retarget/method/target_surface.h).
        const retarget::SourceGrid grid =
            retarget::source_grid_for(kind.target, motion.curve(drives[static_cast<std::size_t>(d)].mirrored).grid);
        out.source_grid = pack_grid(grid);
        out.grid_columns = static_cast<std::uint32_t>(grid.columns);
        out.grid_rows = static_cast<std::uint32_t>(grid.rows);
        out.reach_mode = kind.target.reach == retarget::ReachMode::Drop ? CROWD_REACH_DROP : CROWD_REACH_CLAMP;
      }
    }
    // Does any joint hang off a driven chain's joint without being the chain's next joint? Then
    // the compute pass must carry the solved rotations down to it (a hand's fingers).
    for (const auto& drive : drives) {
      const auto& chain = skeleton.chains[static_cast<std::size_t>(drive.chain)].joints;
      for (std::size_t j = 1; j < skeleton.joints.size(); ++j) {
        const auto at = std::find(chain.begin(), chain.end(), skeleton.joints[j].parent);
        if (at != chain.end() && (at + 1 == chain.end() || *(at + 1) != static_cast<int>(j)))
          g.flags |= CROWD_KIND_TRACKS_ROTATIONS;
      }
    }
    // A kind with a skinned mesh draws it for near characters (engine/skinned_meshes.h): its
    // vertices follow every joint's rotation, so the pass tracks them all.
    if (has_skinned_mesh(kind)) {
      g.mesh = ++mesh_kinds;
      g.flags |= CROWD_KIND_TRACKS_ROTATIONS;
    }
    data.kinds.push_back(g);
  }
  if (data.chain_joints.empty()) data.chain_joints.push_back(0);  // no empty storage buffers
}

// The ONE stored curve and what every character shares about it.
void pack_motion(const retarget::Scene& scene, const retarget::CrowdMotion& motion, CrowdGpuData& data) {
  data.curve.push_back(glm::vec4(0.0f));
  if (scene.motion.enabled) {
    const auto& curve = motion.curve(false);
    data.curve.clear();
    for (const auto& v : curve.vertices) data.curve.emplace_back(v.position, v.time);
    gpu::MotionUniforms& m = data.motion;
    m.source[0] = pack_surface(curve.surface);
    m.source[1] = pack_surface(motion.curve(true).surface);
    const retarget::PlaybackMode mode = retarget::resolved_playback(curve, scene.motion.playback);
    const std::uint32_t playback = mode == retarget::PlaybackMode::Loop       ? CROWD_PLAYBACK_LOOP
                                   : mode == retarget::PlaybackMode::PingPong ? CROWD_PLAYBACK_PING_PONG
                                                                              : CROWD_PLAYBACK_CLAMP;
    m.curve_info = glm::uvec4(curve.vertices.size(), playback, 0u, 0u);
    m.timing = glm::vec4(curve.vertices.front().time, retarget::playback_length(curve), curve.closed ? 1.0f : 0.0f,
                         curve.period);
    m.ik = glm::vec4(scene.motion.tolerance, static_cast<float>(scene.motion.iterations), 0.0f, 0.0f);
  }
}

// Per character: its parameters, bone scales and driven chains, worked out by the CPU reference.
void pack_characters(const retarget::Scene& scene, const retarget::CrowdMotion& motion,
                     std::span<const retarget::Character> characters, CrowdGpuData& data) {
  const auto& spec = scene.characters;
  data.characters.reserve(characters.size());
  const bool fits = std::any_of(spec.kinds.begin(), spec.kinds.end(),
                                [](const retarget::KindSpec& kind) { return kind.target.reach == retarget::ReachMode::Fit; });
  for (const auto& character : characters) {
    const auto& kind = spec.kinds[static_cast<std::size_t>(character.kind)];
    const auto drives = motion.drives(character.kind);
    gpu::CharacterGpu g{};
    g.position = character.position;
    g.yaw = character.yaw;
    g.tint = character.tint;
    g.phase = character.phase;
    g.speed = character.speed;
    // Worked out once: the bounds, the bone scales and every drive need them.
    const retarget::Proportions proportions = retarget::character_proportions(spec, character);
    const glm::vec4 bounds = retarget::character_bounds(scene, motion, character, proportions);
    g.bounds_center = glm::vec3(bounds);
    g.bounds_radius = bounds.w;
    g.kind = static_cast<std::uint32_t>(character.kind);
    g.first_joint = static_cast<std::uint32_t>(data.joint_count);
    g.first_drive = static_cast<std::uint32_t>(data.drive_count);
    data.bone_scales.insert(data.bone_scales.end(), proportions.bone_scale.begin(), proportions.bone_scale.end());
    for (std::size_t d = 0; d < drives.size(); ++d) {
      const retarget::CharacterRetarget r = motion.make_drive(character, d, proportions);
      gpu::DriveGpu drive{};
      drive.chain_root = r.chain_root;
      drive.height_scale = r.mapping.height_scale();
      drive.target = pack_surface(r.mapping.target());
      drive.target_grid = pack_grid(r.mapping.target_grid());
      drive.reach = glm::vec4(r.reach.min_reach, r.reach.max_reach, r.reach.max_angle, r.reach.min_angle);
      drive.reach_axis = glm::vec4(r.reach.axis, 0.0f);
      data.drives.push_back(drive);
      if (fits) data.fits.push_back(r.fit);
    }
    data.characters.push_back(g);
    data.joint_count += kind.skeleton.joints.size();
    data.drive_count += drives.size();
    data.bone_count += kind.skeleton.joints.size() - 1;
  }
}

}  // namespace

CrowdGpuData pack_crowd(const retarget::Scene& scene, const retarget::CrowdMotion& motion,
                        std::span<const retarget::Character> characters) {
  CrowdGpuData data;
  pack_kinds(scene, motion, data);
  pack_motion(scene, motion, data);
  pack_characters(scene, motion, characters, data);
  return data;
}

}  // namespace crowd::engine
