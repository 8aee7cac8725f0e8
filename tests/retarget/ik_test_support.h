// Shared by the IK and joint-limit tests: seeded random numbers that are the same on every
// platform, random chains, and the similarity transforms (translation, rotation, uniform scale,
// mirror) under which every solve must commute with its inputs.
#pragma once
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "retarget/ik/direction_math.h"
#include "retarget/ik/ik_chain.h"
#include "retarget/ik/joint_limits.h"

namespace crowd::retarget {
// Statuses by name in failure messages.
inline void PrintTo(IkStatus status, std::ostream* out) { *out << to_string(status); }
}  // namespace crowd::retarget

namespace crowd::retarget::test {

constexpr float kPi = 3.14159265358979f;

// std::uniform_real_distribution differs between standard libraries; this does not.
class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}
  float unit() { return static_cast<float>(engine_() >> 8) * (1.0f / 16777216.0f); }  // [0, 1)
  float in(float low, float high) { return low + (high - low) * unit(); }
  int integer(int low, int high) {
    return low + static_cast<int>(engine_() % static_cast<std::uint32_t>(high - low + 1));
  }
  glm::vec3 direction() {
    // Uniform on the sphere: z uniform in [-1, 1], longitude uniform.
    const float z = in(-1.0f, 1.0f);
    const float longitude = in(0.0f, 2.0f * kPi);
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return {r * std::cos(longitude), r * std::sin(longitude), z};
  }
  glm::quat rotation() { return glm::angleAxis(in(0.0f, 2.0f * kPi), direction()); }

 private:
  std::mt19937 engine_;
};

// A chain with its storage, so that tests can build, copy and transform chains freely.
struct TestChain {
  std::vector<float> lengths;
  std::vector<glm::vec3> rest_directions;
  std::vector<JointLimit> limits;
  glm::quat root_frame{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 root{0.0f};

  IkChain view() const { return IkChain{lengths, rest_directions, limits, root_frame}; }
  float total_length() const {
    float total = 0.0f;
    for (const float l : lengths) total += l;
    return total;
  }
  // The rest pose: every local rotation the identity, so every bone lies along
  // root_frame · rest_direction.
  std::vector<glm::vec3> rest_pose() const {
    std::vector<glm::vec3> positions{root};
    for (std::size_t i = 0; i < lengths.size(); ++i)
      positions.push_back(positions.back() + (root_frame * rest_directions[i]) * lengths[i]);
    return positions;
  }
};

inline const glm::vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);

// `links` bones of `length` m standing straight up from the origin.
inline TestChain upright(int links, float length = 1.0f) {
  TestChain chain;
  chain.lengths.assign(static_cast<std::size_t>(links), length);
  chain.rest_directions.assign(static_cast<std::size_t>(links), kY);
  return chain;
}

// A random chain of `links` bones, lengths in [0.05, 0.5] m, random rest directions, no limits.
inline TestChain random_chain(Random& random, int links) {
  TestChain chain;
  chain.root = glm::vec3(random.in(-1.0f, 1.0f), random.in(0.0f, 2.0f), random.in(-1.0f, 1.0f));
  for (int i = 0; i < links; ++i) {
    chain.lengths.push_back(random.in(0.05f, 0.5f));
    chain.rest_directions.push_back(random.direction());
  }
  return chain;
}

// A point at `distance` from `root` in a random direction.
inline glm::vec3 point_at(Random& random, glm::vec3 root, float distance) {
  return root + random.direction() * distance;
}

// x -> scale · U x + translation with U orthogonal (a rotation, or a rotation and a mirror).
struct Similarity {
  glm::mat3 orthogonal{1.0f};
  float scale = 1.0f;
  glm::vec3 translation{0.0f};

  float handedness() const { return glm::determinant(orthogonal) < 0.0f ? -1.0f : 1.0f; }
  glm::vec3 point(glm::vec3 p) const { return scale * (orthogonal * p) + translation; }
  glm::vec3 direction(glm::vec3 d) const { return orthogonal * d; }
  // A rotation axis is a pseudovector: a mirror reverses it.
  glm::vec3 axis(glm::vec3 a) const { return handedness() * (orthogonal * a); }
  // The rotation U R U^-1, itself a rotation even when U mirrors; exact in float when U is a
  // diagonal of ±1 (the rotation axis is a pseudovector: axis() of the quaternion's vector part).
  glm::quat rotation(glm::quat q) const {
    if (is_diagonal()) {
      const glm::vec3 v = axis(glm::vec3(q.x, q.y, q.z));
      return glm::quat(q.w, v.x, v.y, v.z);
    }
    return glm::normalize(glm::quat_cast(orthogonal * glm::mat3_cast(q) * glm::transpose(orthogonal)));
  }
  bool is_diagonal() const {
    return orthogonal[0][1] == 0 && orthogonal[0][2] == 0 && orthogonal[1][0] == 0 && orthogonal[1][2] == 0 &&
           orthogonal[2][0] == 0 && orthogonal[2][1] == 0;
  }
  // Whether float arithmetic commutes with it exactly: a diagonal of ±1, a power-of-two scale,
  // no translation. Only these can be held to the results of rounding-sensitive solves.
  bool is_exact() const {
    return is_diagonal() && translation == glm::vec3(0.0f) &&
           std::exp2(std::round(std::log2(scale))) == scale;
  }

  // The whole chain seen through this transform: a solve of the result equals this transform
  // applied to a solve of `chain` (see retarget/ik/ik_chain.h: local directions move with U).
  TestChain chain(const TestChain& chain) const {
    TestChain out = chain;
    out.root = point(chain.root);
    out.root_frame = rotation(chain.root_frame);
    for (float& l : out.lengths) l *= scale;
    for (glm::vec3& d : out.rest_directions) d = direction(d);
    for (JointLimit& limit : out.limits)
      limit.axis = limit.kind == LimitKind::Hinge ? axis(limit.axis) : direction(limit.axis);
    return out;
  }
  std::vector<glm::vec3> points(const std::vector<glm::vec3>& ps) const {
    std::vector<glm::vec3> out;
    for (const glm::vec3& p : ps) out.push_back(point(p));
    return out;
  }
};

// The parents the issue asks every property to be re-tested under.
inline std::vector<Similarity> parent_transforms() {
  const glm::mat3 rotation =
      glm::mat3_cast(glm::angleAxis(1.1f, glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f))));
  const glm::mat3 mirror_x(glm::vec3(-1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f),
                           glm::vec3(0.0f, 0.0f, 1.0f));
  return {
      Similarity{glm::mat3(1.0f), 1.0f, glm::vec3(3.0f, -2.0f, 5.0f)},      // translated
      Similarity{rotation, 1.0f, glm::vec3(0.0f)},                          // rotated
      Similarity{glm::mat3(1.0f), 2.5f, glm::vec3(0.0f)},                   // scaled up
      Similarity{glm::mat3(1.0f), 0.2f, glm::vec3(0.0f)},                   // scaled down
      Similarity{mirror_x, 1.0f, glm::vec3(0.0f)},                          // mirrored
      Similarity{mirror_x * rotation, 1.7f, glm::vec3(-4.0f, 1.0f, 2.0f)},  // all at once
      Similarity{mirror_x, 4.0f, glm::vec3(0.0f)},                          // exact: mirrored, scaled up
      Similarity{glm::mat3(1.0f), 0.5f, glm::vec3(0.0f)},                   // exact: scaled down
  };
}

// Bit-for-bit equality of float arrays (determinism).
inline bool same_bits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c)
      if (std::bit_cast<std::uint32_t>(a[i][c]) != std::bit_cast<std::uint32_t>(b[i][c])) return false;
  return true;
}

inline bool all_finite(const std::vector<glm::vec3>& ps) {
  for (const glm::vec3& p : ps)
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return false;
  return true;
}

// Random limits on a chain: each joint free, a hinge (axis perpendicular to the rest direction,
// a range around rest) or a cone about the rest direction, a third each.
inline void add_random_limits(Random& random, TestChain& chain) {
  chain.limits.clear();
  for (const glm::vec3& rest : chain.rest_directions) {
    JointLimit limit;
    const int kind = random.integer(0, 2);
    if (kind == 1) {
      limit.kind = LimitKind::Hinge;
      limit.axis = rotate_about(any_perpendicular(rest), rest, random.in(0.0f, 2.0f * kPi));
      limit.min_angle = random.in(-2.0f, 0.0f);
      limit.max_angle = random.in(0.0f, 2.0f);
    } else if (kind == 2) {
      limit.kind = LimitKind::Cone;
      limit.axis = rest;
      limit.max_angle = random.in(0.2f, 1.0f);
    }
    chain.limits.push_back(limit);
  }
}

// The effector of a random pose that every limit allows: a target the chain can reach.
inline glm::vec3 random_allowed_effector(Random& random, const TestChain& chain) {
  glm::quat frame = chain.root_frame;
  glm::vec3 p = chain.root;
  for (std::size_t i = 0; i < chain.lengths.size(); ++i) {
    const glm::vec3 rest = chain.rest_directions[i];
    glm::vec3 local = safe_normalize(rest + random.direction() * random.in(0.0f, 1.5f), rest);
    if (!chain.limits.empty()) local = apply_joint_limit(chain.limits[i], rest, local).direction;
    p += (frame * local) * chain.lengths[i];
    frame = glm::normalize(frame * minimal_rotation(rest, local));
  }
  return p;
}

using Solver = IkResult (*)(const IkChain&, glm::vec3, const IkOptions&, std::span<glm::vec3>);

struct Solved {
  std::vector<glm::vec3> positions;
  IkResult result;
};

// Solves from `seed`, or from the rest pose when `seed` is empty.
inline Solved run(Solver solve, const TestChain& chain, glm::vec3 target, const IkOptions& options,
                  std::vector<glm::vec3> seed = {}) {
  Solved solved{seed.empty() ? chain.rest_pose() : std::move(seed), {}};
  solved.result = solve(chain.view(), target, options, solved.positions);
  return solved;
}

// What every pose a solver returns must satisfy: finite, root kept, every bone its length, every
// limit met (measured as ik_chain.h defines the frames), and a result that tells the truth.
inline void expect_valid_pose(const TestChain& chain, const Solved& s, glm::vec3 target,
                              const IkOptions& options) {
  ASSERT_TRUE(all_finite(s.positions));
  ASSERT_EQ(s.positions.size(), chain.lengths.size() + 1);
  EXPECT_EQ(s.positions[0], chain.root);
  const float total = chain.total_length();
  const float slack = 1e-5f * total + 1e-6f * glm::length(chain.root);
  for (std::size_t i = 0; i < chain.lengths.size(); ++i)
    EXPECT_NEAR(glm::distance(s.positions[i], s.positions[i + 1]), chain.lengths[i], slack) << "bone " << i;
  EXPECT_NEAR(s.result.error, glm::distance(s.positions.back(), target),
              1e-6f * (total + glm::length(target)));
  EXPECT_GE(s.result.iterations, 0);
  EXPECT_LE(s.result.iterations, options.max_iterations);
  EXPECT_EQ(s.result.status == IkStatus::Reached, s.result.error <= options.tolerance);

  if (chain.limits.empty()) return;
  std::vector<glm::quat> local(s.positions.size()), global(s.positions.size());
  chain_rotations(chain.view(), s.positions, local, global);
  for (std::size_t i = 0; i < chain.lengths.size(); ++i) {
    const JointLimit& limit = chain.limits[i];
    if (limit.kind == LimitKind::None || chain.lengths[i] == 0.0f) continue;
    const glm::quat parent = i == 0 ? chain.root_frame : global[i - 1];
    const glm::vec3 direction = glm::conjugate(parent) * glm::normalize(s.positions[i + 1] - s.positions[i]);
    constexpr float kAngleSlack = 1e-4f;
    if (limit.kind == LimitKind::Hinge) {
      EXPECT_LE(hinge_plane_deviation(limit.axis, direction), kAngleSlack) << "hinge " << i;
      const float angle = hinge_angle(limit.axis, chain.rest_directions[i], direction);
      EXPECT_GE(angle, limit.min_angle - kAngleSlack) << "hinge " << i;
      EXPECT_LE(angle, limit.max_angle + kAngleSlack) << "hinge " << i;
    } else {
      EXPECT_LE(angle_between(direction, limit.axis), limit.max_angle + kAngleSlack) << "cone " << i;
    }
  }
}

// Seeded property: over `count` random chains of 2 … 16 bones (every fifth with one zero-length
// bone) and targets at a random distance within [2 %, max_fraction] of the way from the minimum
// to the maximum reach, every solve from the rest pose is valid and reaches the target within
// `relative_tolerance` × the chain's length. Returns the most iterations any solve needed.
inline int check_reaches_reachable_targets(Solver solve, float relative_tolerance, int max_iterations,
                                           float max_fraction, std::uint32_t seed, int count) {
  Random random(seed);
  int most = 0;
  for (int i = 0; i < count; ++i) {
    TestChain chain = random_chain(random, random.integer(2, 16));
    if (i % 5 == 0)
      chain.lengths[static_cast<std::size_t>(random.integer(0, static_cast<int>(chain.lengths.size()) - 1))] =
          0.0f;
    const ReachLimits reach = chain_reach(chain.lengths);
    const float span = reach.max_reach - reach.min_reach;
    const glm::vec3 target =
        point_at(random, chain.root, reach.min_reach + span * random.in(0.02f, max_fraction));
    const IkOptions options{relative_tolerance * chain.total_length(), max_iterations};
    const Solved s = run(solve, chain, target, options);
    SCOPED_TRACE(testing::Message() << "case " << i << ", " << chain.lengths.size() << " bones");
    expect_valid_pose(chain, s, target, options);
    EXPECT_EQ(s.result.status, IkStatus::Reached)
        << "error " << s.result.error << " after " << s.result.iterations;
    most = std::max(most, s.result.iterations);
  }
  return most;
}

// Seeded property with limits: targets that an allowed pose reaches; every solve is valid (limits
// met) and most reach. Returns how many of `count` reached.
inline int check_limited_chains(Solver solve, float relative_tolerance, int max_iterations,
                                std::uint32_t seed, int count) {
  Random random(seed);
  int reached = 0;
  for (int i = 0; i < count; ++i) {
    TestChain chain = random_chain(random, random.integer(2, 16));
    add_random_limits(random, chain);
    chain.root_frame = random.rotation();
    const glm::vec3 target = random_allowed_effector(random, chain);
    const IkOptions options{relative_tolerance * chain.total_length(), max_iterations};
    const Solved s = run(solve, chain, target, options);
    SCOPED_TRACE(testing::Message() << "case " << i << ", " << chain.lengths.size() << " bones");
    expect_valid_pose(chain, s, target, options);
    EXPECT_NE(s.result.status, IkStatus::OutOfReach);
    reached += s.result.status == IkStatus::Reached ? 1 : 0;
  }
  return reached;
}

// Seeded property: solving a transformed problem gives the transformed solution, under every
// parent of parent_transforms(), with and without limits, for targets in and out of reach.
// With limits the iterations are sensitive to rounding (a target moved by 1e-6 of the chain's
// length can end in a pose that differs by a good part of it, when the limits stop the chain
// short), so limited solves are held to the transformed solution only under the exact
// transforms, and to validity under all.
inline void check_commutes_with_parents(Solver solve, float relative_tolerance, int max_iterations,
                                        float relative_agreement, std::uint32_t seed, int count) {
  Random random(seed);
  for (const Similarity& t : parent_transforms()) {
    for (int i = 0; i < count; ++i) {
      TestChain chain = random_chain(random, random.integer(2, 16));
      if (i % 2 == 1) add_random_limits(random, chain);
      const float reach = chain.total_length();
      const glm::vec3 target = i % 4 == 3   ? point_at(random, chain.root, reach * 1.3f)
                               : i % 2 == 1 ? random_allowed_effector(random, chain)
                                            : point_at(random, chain.root, reach * random.in(0.1f, 0.9f));
      const IkOptions options{relative_tolerance * chain.total_length(), max_iterations};
      const Solved original = run(solve, chain, target, options);
      const TestChain moved_chain = t.chain(chain);
      const IkOptions moved_options{options.tolerance * t.scale, max_iterations};
      const Solved moved = run(solve, moved_chain, t.point(target), moved_options);
      SCOPED_TRACE(testing::Message()
                   << "case " << i << ", " << chain.lengths.size() << " bones, scale " << t.scale);
      expect_valid_pose(moved_chain, moved, t.point(target), moved_options);
      if (!chain.limits.empty() && !t.is_exact()) continue;
      const float agreement = relative_agreement * chain.total_length() * t.scale;
      for (std::size_t k = 0; k < original.positions.size(); ++k)
        EXPECT_LE(glm::distance(moved.positions[k], t.point(original.positions[k])), agreement)
            << "joint " << k;
    }
  }
}

// Same input, same output bits; and solving again from the output (the next frame with the
// same target) of an out-of-reach target does not move the chain: no jitter.
inline void check_deterministic(Solver solve, std::uint32_t seed, int count) {
  Random random(seed);
  for (int i = 0; i < count; ++i) {
    TestChain chain = random_chain(random, random.integer(2, 16));
    if (i % 2 == 0) add_random_limits(random, chain);
    const glm::vec3 target = point_at(random, chain.root, chain.total_length() * random.in(0.0f, 1.5f));
    const IkOptions options{1e-4f, 32};
    const Solved a = run(solve, chain, target, options);
    const Solved b = run(solve, chain, target, options);
    EXPECT_TRUE(same_bits(a.positions, b.positions)) << i;
    EXPECT_EQ(std::bit_cast<std::uint32_t>(a.result.error), std::bit_cast<std::uint32_t>(b.result.error));
    EXPECT_EQ(a.result.iterations, b.result.iterations);
  }
  TestChain chain = random_chain(random, 6);
  const glm::vec3 far_away = chain.root + glm::vec3(0, 10, 0);
  const Solved first = run(solve, chain, far_away, IkOptions{});
  const Solved second = run(solve, chain, far_away, IkOptions{}, first.positions);
  EXPECT_EQ(first.result.status, IkStatus::OutOfReach);
  EXPECT_TRUE(same_bits(first.positions, second.positions));
}

// Degenerate but finite inputs: all lengths zero, every joint on the root, zero rest directions,
// targets on the root and very far away, a zero tolerance; never NaN, always the right sizes.
inline void check_never_nan(Solver solve) {
  TestChain chain;
  chain.lengths = {0.0f, 0.0f, 0.0f};
  chain.rest_directions = {glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(0.0f)};
  chain.limits = {JointLimit{LimitKind::Hinge, glm::vec3(0.0f), 0.0f, 1.0f}, JointLimit{},
                  JointLimit{LimitKind::Cone, glm::vec3(0.0f), 0.0f, 0.5f}};
  for (const glm::vec3 target :
       {glm::vec3(0.0f), glm::vec3(1e15f, -1e15f, 3.0f), glm::vec3(0.0f, 1e-30f, 0.0f)}) {
    for (const bool limited : {false, true}) {
      TestChain c = chain;
      if (!limited) c.limits.clear();
      const Solved zero =
          run(solve, c, target, IkOptions{0.0f, 8}, std::vector<glm::vec3>(4, glm::vec3(0.0f)));
      EXPECT_TRUE(all_finite(zero.positions));
      EXPECT_TRUE(std::isfinite(zero.result.error));
      c.lengths = {1.0f, 1e-20f, 2.0f};
      const Solved tiny =
          run(solve, c, target, IkOptions{0.0f, 8}, std::vector<glm::vec3>(4, glm::vec3(0.0f)));
      EXPECT_TRUE(all_finite(tiny.positions));
    }
  }
}

}  // namespace crowd::retarget::test
