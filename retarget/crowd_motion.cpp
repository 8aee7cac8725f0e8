#include "retarget/crowd_motion.h"

#include <cmath>
#include <stdexcept>

#include "retarget/curve_mirror.h"

namespace crowd::retarget {

CrowdMotion::CrowdMotion(const Scene& scene) : scene_(&scene) {
  if (scene.motion.enabled) mirrored_ = mirror_vector_curve(scene.motion.curve);
  for (const KindSpec& kind : scene.characters.kinds) {
    std::vector<DriveSpec> drives;
    if (scene.motion.enabled) {
      const auto index = [&](const std::string& name) {
        for (std::size_t c = 0; c < kind.skeleton.chains.size(); ++c)
          if (kind.skeleton.chains[c].name == name) return static_cast<int>(c);
        throw std::logic_error("scene kind \"" + kind.name + "\" names an unknown chain " + name);
      };
      drives.push_back({index(kind.chain), false});
      if (!kind.mirror_chain.empty()) drives.push_back({index(kind.mirror_chain), true});
    }
    drives_.push_back(std::move(drives));
  }
}

CharacterRetarget CrowdMotion::make_drive(const Character& character, std::size_t d) const {
  const MotionSpec& motion = scene_->motion;
  const KindSpec& kind = scene_->characters.kinds.at(static_cast<std::size_t>(character.kind));
  const DriveSpec& drive = drives(character.kind)[d];
  CharacterRetargetOptions options;
  options.ratio = motion.ratio;
  options.playback = motion.playback;
  options.time_offset = character.phase;
  options.speed = character.speed;
  options.solver = motion.solver;
  options.ik = {motion.tolerance, motion.iterations};
  return make_character_retarget(curve(drive.mirrored), kind.skeleton,
                                 kind.skeleton.chains[static_cast<std::size_t>(drive.chain)],
                                 character_proportions(scene_->characters, character), options);
}

glm::vec3 character_to_world(const Character& character, glm::vec3 p) {
  const float c = std::cos(character.yaw);
  const float s = std::sin(character.yaw);
  return character.position + glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

void pose_character(const CrowdMotion& motion, const Character& character, std::span<const CharacterRetarget> retargets,
                    float seconds, std::span<glm::vec3> joints_world, std::span<DrivePose> drives) {
  const Scene& scene = motion.scene();
  const Skeleton& skeleton = scene.characters.kinds.at(static_cast<std::size_t>(character.kind)).skeleton;
  const auto specs = motion.drives(character.kind);
  if (joints_world.size() != skeleton.joints.size() || drives.size() != specs.size() || retargets.size() != specs.size())
    throw std::invalid_argument("pose_character: spans do not fit the character's kind");
  const std::size_t n = skeleton.joints.size();
  const Proportions proportions = character_proportions(scene.characters, character);
  const std::vector<glm::vec3> offsets = skeleton.rest_offsets(proportions);

  // Character frame: the solved chains first, then forward kinematics around them. A chain's
  // joints take their solved positions and every chain joint (root to effector) its solved
  // global rotation G_i, the frame its children hang in.
  std::vector<glm::vec3> local(n);
  std::vector<glm::quat> global(n, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  std::vector<char> placed(n, 0), turned(n, 0);
  std::vector<glm::vec3> positions;
  std::vector<glm::quat> local_rotations, global_rotations;
  for (std::size_t d = 0; d < specs.size(); ++d) {
    const Chain& chain = skeleton.chains[static_cast<std::size_t>(specs[d].chain)];
    const std::size_t m = chain.joints.size();
    positions.resize(m);
    local_rotations.resize(m);
    global_rotations.resize(m);
    const RetargetStep step = retarget_step(motion.curve(specs[d].mirrored), retargets[d], seconds, positions,
                                            local_rotations, global_rotations);
    for (std::size_t i = 0; i < m; ++i) {
      const auto j = static_cast<std::size_t>(chain.joints[i]);
      global[j] = global_rotations[i];
      turned[j] = 1;
      if (i == 0) continue;  // the chain root stays where its parent puts it
      local[j] = positions[i];
      placed[j] = 1;
    }
    drives[d].target_world = character_to_world(character, step.target);
    drives[d].clamped = step.clamped;
    drives[d].ik = step.ik;
  }
  // Parents precede children.
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    const auto p = static_cast<std::size_t>(parent < 0 ? 0 : parent);
    if (!placed[j]) local[j] = parent < 0 ? offsets[j] : local[p] + global[p] * offsets[j];
    if (!turned[j] && parent >= 0) global[j] = global[p];
  }
  for (std::size_t j = 0; j < n; ++j) joints_world[j] = character_to_world(character, local[j]);
}

}  // namespace crowd::retarget
