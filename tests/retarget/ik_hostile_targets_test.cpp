// Hostile targets through the CPU solvers: a million of them through the analytic two-bone
// solve, FABRIK and CCD, each followed by chain_rotations as the crowd's per-frame step does;
// then that step itself (retarget_step) at hostile times. Targets on the root and a denormal
// away, on the pole's line and the rest line, at and beyond full and least reach, at 1e30 and
// FLT_MAX / 4, on chains with zero-length bones and with limits, then seeded random ones
// (test::Random, a std::mt19937 with a constant seed). Whatever the target, the outputs stay
// finite (joints, rotations, the reported error), bones keep their lengths, and the status and
// iterations stay in their documented ranges.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "retarget/method/character_retarget.h"
#include "retarget/ik/ik_ccd.h"
#include "retarget/ik/ik_fabrik.h"
#include "retarget/ik/ik_two_bone.h"
#include "tests/retarget/ik_test_support.h"

namespace crowd::retarget {
namespace {

using test::Random;
using test::TestChain;

constexpr int kTotalTargets = 1'000'000;
constexpr float kDenormal = std::numeric_limits<float>::denorm_min();
constexpr float kHugeValues[] = {1e30f, -1e30f, FLT_MAX / 4.0f, -FLT_MAX / 4.0f};
// Component values for targets: zero, denormals, the smallest normal, huge ones.
constexpr float kHostileComponents[] = {0.0f,   -0.0f,  kDenormal,      -kDenormal,      FLT_MIN / 2.0f,
                                        FLT_MIN, 1e-30f, 1e30f,          -1e30f,          FLT_MAX / 4.0f,
                                        -FLT_MAX / 4.0f};

bool finite(glm::quat q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }

bool status_in_range(IkStatus status) {
  return status == IkStatus::Reached || status == IkStatus::OutOfReach || status == IkStatus::Limited ||
         status == IkStatus::IterationCap;
}

JointLimit hinge(glm::vec3 axis, float min_angle, float max_angle) {
  return JointLimit{LimitKind::Hinge, axis, min_angle, max_angle};
}
JointLimit cone(glm::vec3 axis, float max_angle) { return JointLimit{LimitKind::Cone, axis, 0.0f, max_angle}; }

struct Case {
  std::string name;
  TestChain chain;
  bool two_bone = false;  // solved analytically (else FABRIK and CCD in turn)
  glm::vec3 pole{0.0f, 0.0f, 1.0f};
  float soften = 0.0f;
  // Its share of the random targets: a limited chain's solve costs up to a few hundred times an
  // analytic one, and the whole test is to stay within a few seconds.
  int share = 60;
};

// The chains under test. Rest directions and roots are not axis-aligned where it does not matter,
// so that no solve is accidentally exact.
std::vector<Case> cases() {
  const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const glm::quat turned = glm::angleAxis(0.7f, glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f)));
  std::vector<Case> out;
  const auto two = [&](std::string name, std::vector<float> lengths, std::vector<JointLimit> limits, glm::vec3 pole,
                       float soften) {
    Case c;
    c.name = std::move(name);
    c.chain.lengths = std::move(lengths);
    c.chain.rest_directions = {x, x};
    c.chain.limits = std::move(limits);
    c.chain.root = glm::vec3(0.1f, 1.2f, -0.3f);
    c.chain.root_frame = turned;
    c.two_bone = true;
    c.pole = pole;
    c.soften = soften;
    out.push_back(c);
  };
  two("arm", {0.3f, 0.25f}, {}, -y, 0.0f);
  two("arm softened", {0.3f, 0.25f}, {}, -y, 0.2f);
  two("arm fully softened", {0.3f, 0.25f}, {}, z, 1.0f);
  two("equal bones", {0.3f, 0.3f}, {}, z, 0.0f);
  two("hinged elbow", {0.3f, 0.25f}, {JointLimit{}, hinge(z, 0.0f, 2.967f)}, -y, 0.0f);
  two("two-sided hinge", {0.25f, 0.3f}, {JointLimit{}, hinge(y, -1.0f, 2.0f)}, z, 0.1f);
  two("pole along the bone", {0.3f, 0.25f}, {}, x, 0.0f);
  two("zero pole", {0.3f, 0.25f}, {}, glm::vec3(0.0f), 0.0f);
  two("huge pole", {0.3f, 0.25f}, {}, glm::vec3(1e30f, -1e30f, FLT_MAX / 4.0f), 0.0f);
  two("denormal pole", {0.3f, 0.25f}, {}, glm::vec3(kDenormal, 0.0f, -kDenormal), 0.0f);
  two("zero upper bone", {0.0f, 0.4f}, {}, -y, 0.0f);
  two("zero forearm", {0.4f, 0.0f}, {}, -y, 0.3f);
  two("zero bones", {0.0f, 0.0f}, {}, -y, 0.0f);
  two("hinge, zero forearm", {0.4f, 0.0f}, {JointLimit{}, hinge(z, 0.0f, 2.0f)}, -y, 0.0f);

  const auto chain = [&](std::string name, std::vector<float> lengths, std::vector<glm::vec3> rest,
                         std::vector<JointLimit> limits, int share) {
    Case c;
    c.name = std::move(name);
    c.share = share;
    c.chain.lengths = std::move(lengths);
    c.chain.rest_directions = std::move(rest);
    c.chain.limits = std::move(limits);
    c.chain.root = glm::vec3(-0.4f, 0.9f, 0.2f);
    c.chain.root_frame = turned;
    out.push_back(c);
  };
  const glm::vec3 slant = glm::normalize(glm::vec3(1.0f, 0.3f, -0.2f));
  chain("arm, iterative", {0.3f, 0.25f}, {x, x}, {}, 40);
  chain("four bones, one zero", {0.2f, 0.0f, 0.3f, 0.15f}, {x, slant, y, x}, {}, 30);
  chain("zero chain", {0.0f, 0.0f, 0.0f}, {y, y, y}, {}, 20);
  chain("hinged arm, iterative", {0.3f, 0.25f}, {x, x}, {JointLimit{}, hinge(z, 0.0f, 2.967f)}, 15);
  chain("limited five", {0.2f, 0.2f, 0.0f, 0.2f, 0.1f}, {y, y, y, slant, y},
        {cone(y, 0.6f), hinge(z, -0.5f, 1.5f), JointLimit{}, cone(slant, 1.0f), hinge(x, -2.0f, 0.3f)}, 8);
  chain("tentacle", std::vector<float>(8, 0.2f), std::vector<glm::vec3>(8, y),
        std::vector<JointLimit>(8, cone(y, 0.61f)), 2);
  return out;
}

// The targets every case is driven to before the random ones: on the root and a denormal away,
// on the lines through the root along the pole and the rest direction (where the bend has no
// side), at and beyond full reach and the least reach, and far away in every octant.
std::vector<glm::vec3> special_targets(const Case& c) {
  const glm::vec3 root = c.chain.root;
  const float reach = std::max(c.chain.total_length(), 1e-3f);
  const glm::vec3 rest = c.chain.root_frame * c.chain.rest_directions[0];
  const glm::vec3 pole = safe_normalize(c.pole, glm::vec3(0, 0, 1));
  std::vector<glm::vec3> out = {root, -root};
  for (const float d : {kDenormal, -kDenormal, FLT_MIN / 2.0f, FLT_MIN})
    for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 1, 1)})
      out.push_back(root + d * axis);
  const float least = chain_reach(c.chain.lengths).min_reach / reach;
  for (const glm::vec3 line : {pole, -pole, rest, -rest})
    for (const float s : {0.0f, 1e-7f, 0.05f, 0.3f, 0.5f, 0.999999f, 1.0f, 1.000001f, 2.0f, 1e3f, 1e30f, least,
                          least * 0.999999f, least * 1.000001f})
      out.push_back(root + line * (s * reach));
  for (const float huge : kHugeValues) {
    for (const glm::vec3 direction : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 1, 1),
                                      glm::vec3(1, -1, 1), rest, pole})
      out.push_back(huge * direction);
    out.push_back(root + huge * rest);  // on the rest line, far out
  }
  for (const float a : kHostileComponents)
    for (const float b : kHostileComponents)
      for (const float d : {0.0f, 1e30f, -FLT_MAX / 4.0f}) out.push_back(glm::vec3(a, b, d));
  return out;
}

// A seeded random target: mostly near the chain, else a random direction at a distance spread
// over the whole float range, or components drawn from the hostile values.
glm::vec3 random_target(Random& random, const Case& c) {
  const glm::vec3 root = c.chain.root;
  const float reach = std::max(c.chain.total_length(), 1e-3f);
  switch (random.integer(0, 7)) {
    case 0:
      return root + random.direction() * std::exp2(random.in(-149.0f, 125.0f));
    case 1: {
      const int last = static_cast<int>(std::size(kHostileComponents)) - 1;
      const auto pick = [&] { return kHostileComponents[random.integer(0, last)]; };
      return glm::vec3(pick(), pick(), pick());
    }
    case 2:
      return root + random.direction() * (reach * random.in(0.99f, 1.01f));
    default:
      return root + random.direction() * (reach * random.in(0.0f, 1.5f));
  }
}

// One solve's outputs against what the solvers promise for any finite target: finite joints, the
// root kept, every bone its length, finite unit rotations (chain_rotations, which the crowd step
// calls after every solve), a finite error that is the effector's true distance from the target,
// and a status and an iteration count in their documented ranges.
struct Check {
  std::vector<glm::vec3> positions;
  std::vector<glm::quat> local, global;
  int failures = 0;

  void expect(const Case& c, const char* solver, glm::vec3 target, const IkResult& result,
              const IkOptions& options) {
    const float total = c.chain.total_length();
    std::ostringstream why;
    bool pose_ok = test::all_finite(positions) && positions[0] == c.chain.root;
    if (!pose_ok) why << " joints not finite or root moved;";
    for (std::size_t i = 0; i < c.chain.lengths.size() && pose_ok; ++i) {
      const float length = glm::distance(positions[i], positions[i + 1]);
      if (!(std::fabs(length - c.chain.lengths[i]) <= 1e-5f * total + 1e-7f)) {
        why << " bone " << i << " is " << length << " long;";
        pose_ok = false;
      }
    }
    if (pose_ok) {
      chain_rotations(c.chain.view(), positions, local, global);
      for (std::size_t i = 0; i < local.size(); ++i)
        if (!finite(local[i]) || !finite(global[i]) || std::fabs(glm::length(local[i]) - 1.0f) > 1e-4f ||
            std::fabs(glm::length(global[i]) - 1.0f) > 1e-4f)
          why << " rotation " << i << " not a finite unit quaternion;";
      // The true distance, in double: its square cannot overflow.
      const double distance = glm::length(glm::dvec3(positions.back()) - glm::dvec3(target));
      if (!std::isfinite(result.error) || !(std::fabs(result.error - distance) <= 1e-6 * distance + 1e-6 * total))
        why << " error " << result.error << " but the effector is " << distance << " away;";
    }
    if (!status_in_range(result.status)) why << " status out of range;";
    if (result.iterations < 0 || result.iterations > (c.two_bone ? 0 : options.max_iterations))
      why << " iterations out of range;";
    if (!c.two_bone && (result.status == IkStatus::Reached) != (result.error <= options.tolerance))
      why << " status disagrees with the error;";
    if (why.str().empty()) return;
    if (++failures > 20) return;  // the first ones say enough
    ADD_FAILURE() << c.name << ", " << solver << ", target (" << target.x << ", " << target.y << ", " << target.z
                  << "):" << why.str() << " status " << to_string(result.status) << ", " << result.iterations
                  << " iterations, effector (" << positions.back().x << ", " << positions.back().y << ", "
                  << positions.back().z << ")";
  }
};

TEST(IkHostileTargets, EverySolverStaysFiniteAndInRange) {
  const std::vector<Case> all = cases();
  std::vector<std::vector<glm::vec3>> specials;
  std::size_t special_count = 0;
  int shares = 0;
  for (const Case& c : all) {
    specials.push_back(special_targets(c));
    special_count += specials.back().size();
    shares += c.share;
  }
  ASSERT_LT(special_count, static_cast<std::size_t>(kTotalTargets));
  const std::size_t random_count = kTotalTargets - special_count;
  std::vector<std::size_t> random_per_case;
  std::size_t dealt = 0;
  for (const Case& c : all) {
    random_per_case.push_back(random_count * static_cast<std::size_t>(c.share) / static_cast<std::size_t>(shares));
    dealt += random_per_case.back();
  }
  random_per_case[0] += random_count - dealt;

  Random random(20240611);
  const IkOptions options{1e-4f, 32};
  std::size_t solved = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Case& c = all[k];
    const std::vector<glm::vec3> rest = c.chain.rest_pose();
    Check check{rest, std::vector<glm::quat>(rest.size()), std::vector<glm::quat>(rest.size())};
    const auto drive = [&](glm::vec3 target, std::size_t i) {
      if (c.two_bone) {
        // The analytic solve reads only the root of its seed, so each solve starts from the last.
        const IkResult result = solve_two_bone(c.chain.view(), check.positions, target, {c.pole, c.soften});
        check.expect(c, "two-bone", target, result, options);
        return;
      }
      // The crowd seeds every frame with the rest pose; a warm start from the last pose, however
      // hostile its target was, must be as safe.
      if (i % 2 == 0) check.positions = rest;
      const bool ccd = (i / 2) % 2 == 1;
      const IkResult result = ccd ? solve_ccd(c.chain.view(), target, options, check.positions)
                                  : solve_fabrik(c.chain.view(), target, options, check.positions);
      check.expect(c, ccd ? "CCD" : "FABRIK", target, result, options);
    };
    std::size_t i = 0;
    for (const glm::vec3& target : specials[k]) drive(target, i++);
    for (std::size_t r = 0; r < random_per_case[k]; ++r) drive(random_target(random, c), i++);
    solved += i;
    EXPECT_EQ(check.failures, 0) << c.name;
  }
  EXPECT_EQ(solved, static_cast<std::size_t>(kTotalTargets));
}

// A target 1e30 or FLT_MAX / 4 away is just far: every solver ends where it ends for a target
// 1e18 away in the same direction (whose squared distance still fits a float), and a pole's
// length, however large, does not change the bend. Their squares overflow a float: normalised
// naively their directions come out zero, and FABRIK would lay every bone onto the root, CCD turn
// no joint, and a pole past 1e19 lose its side.
TEST(IkHostileTargets, HugeTargetsAndPolesActLikeFarAndUnitOnes) {
  Random random(5);
  const IkOptions options{1e-4f, 32};
  for (const Case& c : cases()) {
    const float reach = std::max(c.chain.total_length(), 1e-3f);
    std::vector<glm::vec3> directions = {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::normalize(glm::vec3(1, 1, 1)),
                                         c.chain.root_frame * c.chain.rest_directions[0]};
    for (int i = 0; i < 20; ++i) directions.push_back(random.direction());
    const auto effector = [&](glm::vec3 target, glm::vec3 pole, int solver) {
      std::vector<glm::vec3> positions = c.chain.rest_pose();
      if (solver == 0) solve_two_bone(c.chain.view(), positions, target, {pole, c.soften});
      if (solver == 1) solve_fabrik(c.chain.view(), target, options, positions);
      if (solver == 2) solve_ccd(c.chain.view(), target, options, positions);
      return positions;
    };
    for (const int solver : c.two_bone ? std::vector<int>{0} : std::vector<int>{1, 2}) {
      for (const glm::vec3& d : directions) {
        const std::vector<glm::vec3> far = effector(c.chain.root + d * 1e18f, c.pole, solver);
        const float far_miss = angle_between(far.back() - c.chain.root, d);
        for (const float huge : {1e30f, FLT_MAX / 4.0f}) {
          const std::vector<glm::vec3> pose = effector(c.chain.root + d * huge, c.pole, solver);
          if (ik_detail::has_limits(c.chain.view())) {
            // With limits the passes amplify rounding (ik_test_support.h), and the two directions
            // differ by rounding: held to pointing as well as the far solve does.
            const float miss = angle_between(pose.back() - c.chain.root, d);
            EXPECT_LE(miss, far_miss + 0.05f) << c.name << ", solver " << solver << ", direction (" << d.x << ", "
                                              << d.y << ", " << d.z << ") at " << huge;
            continue;
          }
          for (std::size_t j = 0; j < pose.size(); ++j)
            EXPECT_LE(glm::distance(pose[j], far[j]), 1e-5f * reach)
                << c.name << ", solver " << solver << ", joint " << j << ", direction (" << d.x << ", " << d.y << ", "
                << d.z << ") at " << huge;
        }
        if (solver != 0) continue;
        const glm::vec3 target = c.chain.root + d * (0.7f * reach);
        const glm::vec3 pole = safe_normalize(c.pole, glm::vec3(0.0f));
        const std::vector<glm::vec3> unit = effector(target, pole, solver);
        for (const float scale : {1e20f, 1e30f, FLT_MAX / 4.0f}) {
          const std::vector<glm::vec3> pose = effector(target, pole * scale, solver);
          for (std::size_t j = 0; j < pose.size(); ++j)
            EXPECT_LE(glm::distance(pose[j], unit[j]), 1e-5f * reach)
                << c.name << ", joint " << j << ", pole times " << scale;
        }
      }
    }
  }
}

// The crowd's per-frame entry point, at hostile times: whatever the clock says, the chain it
// solves and the rotations it writes are finite.
TEST(IkHostileTargets, TheCrowdStepStaysFiniteAtHostileTimes) {
  VectorCurve curve;
  curve.dimension = 2;
  curve.vertices = {{{0.30f, -0.10f, 0}, 0.0f, true, 0}, {{0.40f, -0.10f, 0}, 1.0f, true, 1},
                    {{0.40f, 0.05f, 0}, 2.0f, true, 2}, {{0.30f, 0.05f, 0}, 3.0f, true, 3}};
  curve.end = 3;
  curve.surface.kind = SurfaceKind::Plane;
  curve.surface.origin = {0.35f, -0.025f, 0};
  curve.grid = {4, 4, -0.1f, 0.1f, -0.1f, 0.1f};
  curve.model = {"arm2", "arm", {0.30f, 0.25f}};
  const Skeleton skeleton = builtin_skeleton("arm2").value();
  const Chain& arm = *skeleton.find_chain("arm");
  std::vector<float> times = {0.0f, -0.0f, kDenormal, -kDenormal, FLT_MIN, FLT_MAX, -FLT_MAX};
  for (const float huge : kHugeValues) times.push_back(huge);
  Random random(77);
  for (int i = 0; i < 2000; ++i) times.push_back(std::exp2(random.in(-149.0f, 127.0f)) * (i % 2 ? -1.0f : 1.0f));
  for (const ChainSolver solver : {ChainSolver::Auto, ChainSolver::Fabrik, ChainSolver::Ccd}) {
    for (const float speed : {1.0f, 1e30f}) {
      CharacterRetargetOptions options;
      options.solver = solver;
      options.speed = speed;
      const CharacterRetarget character =
          make_character_retarget(curve, skeleton, arm, uniform_proportions(skeleton, 0.8f), options);
      std::vector<glm::vec3> joints(3);
      std::vector<glm::quat> local(3), global(3);
      int failures = 0;
      for (const float time : times) {
        const RetargetStep step = retarget_step(curve, character, time, joints, local, global);
        bool ok = test::all_finite({step.target, step.mapped_target}) && test::all_finite(joints) &&
                  std::isfinite(step.ik.error) && status_in_range(step.ik.status) && step.ik.iterations >= 0 &&
                  step.ik.iterations <= options.ik.max_iterations;
        for (std::size_t j = 0; j < joints.size(); ++j) ok = ok && finite(local[j]) && finite(global[j]);
        if (!ok && ++failures <= 10)
          ADD_FAILURE() << "solver " << static_cast<int>(solver) << ", speed " << speed << ", time " << time
                        << ": status " << to_string(step.ik.status) << ", error " << step.ik.error;
      }
    }
  }
}

}  // namespace
}  // namespace crowd::retarget
