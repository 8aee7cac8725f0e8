// bvh_pose: forward kinematics against positions worked out by hand from the files' OFFSETs and
// channel values, and against a small matrix FK written here, apart from the code under test.
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "assets/bvh.h"
#include "tests/assets/bvh_test_files.h"

namespace crowd::assets {
namespace {

using Matrix = std::array<std::array<double, 3>, 3>;
using Vector = std::array<double, 3>;

Matrix product(const Matrix& a, const Matrix& b) {
  Matrix m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) m[i][j] += a[i][k] * b[k][j];
  return m;
}

Vector transformed(const Matrix& a, const Vector& v) {
  Vector out{};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) out[i] += a[i][k] * v[k];
  return out;
}

// The textbook right-handed rotation matrices about X, Y and Z.
Matrix rotation(int axis, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  if (axis == 0) return {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  if (axis == 1) return {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  return {{{c, -s, 0}, {s, c, 0}, {0, 0, 1}}};
}

// Every joint's world position: local = T(offset + positions) · R(first channel) · R(second) ...
std::vector<Vector> matrix_fk(const BvhMotion& motion, int frame) {
  const auto values = motion.frame(frame);
  std::vector<Vector> positions;
  std::vector<Matrix> rotations;
  std::size_t next = 0;
  for (const BvhJoint& joint : motion.joints) {
    Vector t = {joint.offset.x, joint.offset.y, joint.offset.z};
    Matrix r = rotation(0, 0.0);
    for (const BvhChannel channel : joint.channels) {
      const auto index = static_cast<int>(channel);
      if (index < 3) t[static_cast<std::size_t>(index)] += values[next++];
      else r = product(r, rotation(index - 3, values[next++]));
    }
    if (joint.parent < 0) {
      positions.push_back(t);
      rotations.push_back(r);
    } else {
      const auto p = static_cast<std::size_t>(joint.parent);
      const Vector moved = transformed(rotations[p], t);
      positions.push_back({positions[p][0] + moved[0], positions[p][1] + moved[1], positions[p][2] + moved[2]});
      rotations.push_back(product(rotations[p], r));
    }
  }
  return positions;
}

// The largest distance between bvh_pose's and the matrix FK's joints.
double largest_difference(const BvhMotion& motion, int frame) {
  const BvhPose pose = bvh_pose(motion, frame);
  const std::vector<Vector> expected = matrix_fk(motion, frame);
  double largest = 0.0;
  for (std::size_t j = 0; j < expected.size(); ++j) {
    const double dx = pose.positions[j].x - expected[j][0], dy = pose.positions[j].y - expected[j][1],
                 dz = pose.positions[j].z - expected[j][2];
    largest = std::max(largest, std::sqrt(dx * dx + dy * dy + dz * dz));
  }
  return largest;
}

void expect_at(const BvhMotion& motion, const BvhPose& pose, const char* joint, glm::vec3 expected, float tolerance) {
  const int index = motion.find(joint);
  ASSERT_GE(index, 0) << joint;
  const glm::vec3 got = pose.positions[static_cast<std::size_t>(index)];
  EXPECT_NEAR(got.x, expected.x, tolerance) << joint;
  EXPECT_NEAR(got.y, expected.y, tolerance) << joint;
  EXPECT_NEAR(got.z, expected.z, tolerance) << joint;
}

// Frame 1 of the MotionBuilder-style file, by hand. The root stands at its OFFSET (1.5, -2, 0.25)
// plus its positions (X 2, Y 91.5, Z -3), turned 90° about Z (x -> y, y -> -x). The spine's
// OFFSET (0, 10.5, -1.25) turns to (-10.5, 0, -1.25); it turns 90° about Z itself, 180° in all.
// The arm's OFFSET (-15, 5, 0) plus its X position 0.5, turned 180° about Z, is (14.5, -5, 0);
// the arm turns 90° about X. The forearm's (-25, 0, 0) stays on X through that and turns to
// (25, 0, 0); it turns −90° about Z, so the End Site's (-20, 0, 0) becomes (0, 20, 0), then
// (0, 0, 20) through the arm's X turn, which the spine's 180° about Z leaves alone.
// The leg's (8, -5, 0) turns to (5, 8, 0) with the root; its 30° about Y leaves the End Site's
// (0, -45, 0) alone, which the root turns to (45, 0, 0).
TEST(BvhPose, TheMotionBuilderStyleFileByHand) {
  const BvhMotion motion = parse_bvh(testing::motionbuilder_bvh(), "mb.bvh");
  const BvhPose rest = bvh_pose(motion, 0);  // every rotation zero: the offsets added up
  expect_at(motion, rest, "mixamorig:Hips", {1.5f, 88.0f, 0.25f}, 1e-5f);
  expect_at(motion, rest, "mixamorig:RightForeArm_end", {-58.5f, 103.5f, -1.0f}, 1e-5f);
  expect_at(motion, rest, "mixamorig:LeftUpLeg_end", {9.5f, 38.0f, 0.25f}, 1e-5f);

  const BvhPose pose = bvh_pose(motion, 1);
  expect_at(motion, pose, "mixamorig:Hips", {3.5f, 89.5f, -2.75f}, 1e-5f);
  expect_at(motion, pose, "mixamorig:Spine", {-7.0f, 89.5f, -4.0f}, 1e-5f);
  expect_at(motion, pose, "mixamorig:RightArm", {7.5f, 84.5f, -4.0f}, 1e-5f);
  expect_at(motion, pose, "mixamorig:RightForeArm", {32.5f, 84.5f, -4.0f}, 1e-5f);
  expect_at(motion, pose, "mixamorig:RightForeArm_end", {32.5f, 84.5f, 16.0f}, 1e-5f);
  expect_at(motion, pose, "mixamorig:LeftUpLeg", {8.5f, 97.5f, -2.75f}, 1e-5f);
  expect_at(motion, pose, "mixamorig:LeftUpLeg_end", {53.5f, 97.5f, -2.75f}, 1e-5f);
  // An End Site turns with its parent.
  const auto tip = static_cast<std::size_t>(motion.find("mixamorig:RightForeArm_end"));
  EXPECT_EQ(pose.rotations[tip], pose.rotations[tip - 1]);
}

TEST(BvhPose, EveryChannelOrderAgreesWithMatrixFk) {
  const BvhMotion motion = parse_bvh(testing::motionbuilder_bvh(), "mb.bvh");
  for (int frame = 0; frame < motion.frame_count; ++frame) EXPECT_LT(largest_difference(motion, frame), 1e-4) << frame;
}

// RightHand of the CMU wave (file units). Frame 0 is the T-pose cgspeed added: the arm's bones
// from RightArm, OFFSETs (-6.1067, 0, 0) and (-3.63052, 0, 0), straight, turned by RightArm's
// Zrotation 8 (values 79-81 of line 188 are its "8 0 0"): the hand is 9.73722 units out along
// (-cos 8°, -sin 8°, 0), 1.35517 below the shoulder. The other literal positions were worked out
// once by a separate matrix FK script from the OFFSETs and frame rows.
TEST(BvhPose, TheCmuWaveAgreesWithHandCheckedPositions) {
  if (!std::filesystem::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
  const BvhMotion motion = load_bvh(testing::kCmuWave);
  const BvhPose t_pose = bvh_pose(motion, 0);
  expect_at(motion, t_pose, "RightArm", {-3.21803f, 24.06181f, 0.46734f}, 1e-4f);
  expect_at(motion, t_pose, "RightHand", {-12.86049f, 22.70665f, 0.46734f}, 1e-4f);
  const glm::vec3 arm = t_pose.positions[static_cast<std::size_t>(motion.find("RightArm"))];
  const glm::vec3 hand = t_pose.positions[static_cast<std::size_t>(motion.find("RightHand"))];
  const glm::vec3 reach = hand - arm;
  EXPECT_NEAR(reach.x, -9.73722f * std::cos(8.0f * std::numbers::pi_v<float> / 180.0f), 1e-4f);
  EXPECT_NEAR(reach.y, -9.73722f * std::sin(8.0f * std::numbers::pi_v<float> / 180.0f), 1e-4f);
  EXPECT_NEAR(reach.z, 0.0f, 1e-4f);

  const BvhPose waving = bvh_pose(motion, 200);  // mid wave, hand above the shoulder
  expect_at(motion, waving, "RightArm", {-5.49578f, 23.84726f, 6.33321f}, 1e-4f);
  expect_at(motion, waving, "RightHand", {-2.04068f, 28.11544f, 10.96007f}, 1e-4f);
  expect_at(motion, waving, "RightHandIndex1_end", {-1.64439f, 28.89047f, 10.36835f}, 1e-4f);
  const BvhPose turned = bvh_pose(motion, 1500);
  expect_at(motion, turned, "RightHand", {9.18427f, 28.30158f, 6.87973f}, 1e-4f);

  for (const int frame : {0, 200, 1500, motion.frame_count - 1}) EXPECT_LT(largest_difference(motion, frame), 1e-4) << frame;
}

TEST(BvhPose, BoneLengthsStayTheOffsetsOnEveryFrame) {
  if (!std::filesystem::exists(testing::kCmuWave)) GTEST_SKIP() << "shared data absent: " << testing::kCmuWave;
  const BvhMotion motion = load_bvh(testing::kCmuWave);
  for (int frame = 0; frame < motion.frame_count; frame += 97) {
    const BvhPose pose = bvh_pose(motion, frame);
    for (std::size_t j = 1; j < motion.joints.size(); ++j) {
      const auto parent = static_cast<std::size_t>(motion.joints[j].parent);
      EXPECT_NEAR(glm::length(pose.positions[j] - pose.positions[parent]), glm::length(motion.joints[j].offset), 1e-4f)
          << motion.joints[j].name << " at frame " << frame;
    }
  }
  EXPECT_THROW((void)bvh_pose(motion, -1), std::out_of_range);
}

}  // namespace
}  // namespace crowd::assets
