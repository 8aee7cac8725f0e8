#include "retarget/method/crowd_motion.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <system_error>
#include <thread>
#include <stdexcept>

#include "retarget/method/curve_mirror.h"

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
    drive_templates_.emplace_back(drives.size());
    drives_.push_back(std::move(drives));
  }
  // Each kind's reach: an estimate of tens of milliseconds for a limited chain (retarget/
  // limited_reach.h), so the kinds share the cores. Every result has its own slot: the same
  // scene gives the same templates whatever the thread count.
  struct Job {
    std::size_t kind, drive;
  };
  std::vector<Job> jobs;
  for (std::size_t k = 0; k < drives_.size(); ++k)
    for (std::size_t d = 0; d < drives_[k].size(); ++d) jobs.push_back({k, d});
  std::atomic<std::size_t> next{0};
  // One slot per job, so that of several bad kinds the first in the scene is the one reported,
  // whatever the threads' timing.
  std::vector<std::exception_ptr> failures(jobs.size());
  const auto work = [&] {
    for (std::size_t j = next++; j < jobs.size(); j = next++) {
      try {
        const KindSpec& kind = scene.characters.kinds[jobs[j].kind];
        const DriveSpec& drive = drives_[jobs[j].kind][jobs[j].drive];
        const Chain& chain = kind.skeleton.chains[static_cast<std::size_t>(drive.chain)];
        drive_templates_[jobs[j].kind][jobs[j].drive] =
            make_drive_template(curve(drive.mirrored), kind.skeleton, chain,
                                drive_options(static_cast<int>(jobs[j].kind), jobs[j].drive, nullptr));
      } catch (...) {
        failures[j] = std::current_exception();
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), jobs.size());
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: the ones started and this one share the work.
  }
  work();
  for (std::thread& thread : pool) thread.join();
  for (const std::exception_ptr& failure : failures)
    if (failure) std::rethrow_exception(failure);
}

// What every drive of a kind shares (the motion's ratio, playback, solver and its limits, the
// kind's target), and the character's own phase, speed and place.
CharacterRetargetOptions CrowdMotion::drive_options(int kind, std::size_t d, const Character* character) const {
  const MotionSpec& motion = scene_->motion;
  CharacterRetargetOptions options;
  options.ratio = motion.ratio;
  options.playback = motion.playback;
  options.solver = motion.solver;
  options.ik = {motion.tolerance, motion.iterations};
  options.target = scene_->characters.kinds.at(static_cast<std::size_t>(kind)).target;
  options.mirrored = drives(kind)[d].mirrored;
  if (character) {
    options.time_offset = character->phase;
    options.speed = character->speed;
    options.character = {character->position, character->yaw};
  }
  return options;
}

CharacterRetarget CrowdMotion::make_drive(const Character& character, std::size_t d) const {
  return make_drive(character, d, character_proportions(scene_->characters, character));
}

CharacterRetarget CrowdMotion::make_drive(const Character& character, std::size_t d,
                                          const Proportions& proportions) const {
  const KindSpec& kind = scene_->characters.kinds.at(static_cast<std::size_t>(character.kind));
  const DriveSpec& drive = drives(character.kind)[d];
  CharacterRetargetOptions options = drive_options(character.kind, d, &character);
  options.drive_template = &drive_template(character.kind, d);
  return make_character_retarget(curve(drive.mirrored), kind.skeleton,
                                 kind.skeleton.chains[static_cast<std::size_t>(drive.chain)],
                                 proportions, options);
}

glm::vec3 character_to_world(const Character& character, glm::vec3 p) {
  const float c = std::cos(character.yaw);
  const float s = std::sin(character.yaw);
  return character.position + glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
}

void pose_character(const CrowdMotion& motion, const Character& character, std::span<const CharacterRetarget> retargets,
                    float seconds, std::span<glm::vec3> joints_world, std::span<DrivePose> drives) {
  const Skeleton& skeleton = motion.scene().characters.kinds.at(static_cast<std::size_t>(character.kind)).skeleton;
  const std::vector<glm::vec3> offsets =
      skeleton.rest_offsets(character_proportions(motion.scene().characters, character));
  PoseScratch scratch;
  pose_character(motion, character, retargets, offsets, seconds, joints_world, drives, scratch);
}

void pose_character(const CrowdMotion& motion, const Character& character, std::span<const CharacterRetarget> retargets,
                    std::span<const glm::vec3> offsets, float seconds, std::span<glm::vec3> joints_world,
                    std::span<DrivePose> drives, PoseScratch& scratch) {
  pose_character(motion, character, retargets, offsets, seconds, joints_world, {}, drives, scratch);
}

void pose_character(const CrowdMotion& motion, const Character& character, std::span<const CharacterRetarget> retargets,
                    std::span<const glm::vec3> offsets, float seconds, std::span<glm::vec3> joints_world,
                    std::span<glm::quat> joint_rotations, std::span<DrivePose> drives, PoseScratch& scratch) {
  const Scene& scene = motion.scene();
  const Skeleton& skeleton = scene.characters.kinds.at(static_cast<std::size_t>(character.kind)).skeleton;
  const auto specs = motion.drives(character.kind);
  if (joints_world.size() != skeleton.joints.size() || drives.size() != specs.size() ||
      retargets.size() != specs.size() || offsets.size() != skeleton.joints.size() ||
      (!joint_rotations.empty() && joint_rotations.size() != skeleton.joints.size()))
    throw std::invalid_argument("pose_character: spans do not fit the character's kind");
  const std::size_t n = skeleton.joints.size();
  // character_to_world with the heading's cosine and sine taken once (the same operations).
  const float c = std::cos(character.yaw), s = std::sin(character.yaw);
  const auto to_world = [&](glm::vec3 p) { return character.position + glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z); };

  // Character frame: the solved chains first, then forward kinematics around them. A chain's
  // joints take their solved positions and every chain joint (root to effector) its solved
  // global rotation G_i, the frame its children hang in.
  auto& local = scratch.local;
  auto& global = scratch.global;
  local.assign(n, glm::vec3(0.0f));
  global.assign(n, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
  scratch.placed.assign(n, 0);
  scratch.turned.assign(n, 0);
  for (std::size_t d = 0; d < specs.size(); ++d) {
    const Chain& chain = skeleton.chains[static_cast<std::size_t>(specs[d].chain)];
    const std::size_t m = chain.joints.size();
    scratch.positions.resize(m);
    scratch.local_rotations.resize(m);
    scratch.global_rotations.resize(m);
    const RetargetStep step = retarget_step(motion.curve(specs[d].mirrored), retargets[d], seconds, scratch.positions,
                                            scratch.local_rotations, scratch.global_rotations);
    for (std::size_t i = 0; i < m; ++i) {
      const auto j = static_cast<std::size_t>(chain.joints[i]);
      global[j] = scratch.global_rotations[i];
      scratch.turned[j] = 1;
      if (i == 0) continue;  // the chain root stays where its parent puts it
      local[j] = scratch.positions[i];
      scratch.placed[j] = 1;
    }
    drives[d].target_world = to_world(step.target);
    drives[d].clamped = step.clamped;
    drives[d].reach = step.reach;
    drives[d].mapping_case = step.mapping_case;
    drives[d].ik = step.ik;
  }
  // Parents precede children.
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    const auto p = static_cast<std::size_t>(parent < 0 ? 0 : parent);
    if (!scratch.placed[j]) local[j] = parent < 0 ? offsets[j] : local[p] + global[p] * offsets[j];
    if (!scratch.turned[j] && parent >= 0) global[j] = global[p];
  }
  for (std::size_t j = 0; j < n; ++j) joints_world[j] = to_world(local[j]);
  if (!joint_rotations.empty()) std::copy(global.begin(), global.end(), joint_rotations.begin());
}

}  // namespace crowd::retarget
