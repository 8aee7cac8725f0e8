// The Fig. 9 recorder: Model-1's effector goes exactly to reachable targets on its plane,
// unreachable ones move nothing and are not recorded, and a recording is a valid RawCurve.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "retarget/method/curve_recorder.h"
#include "retarget/scene/input_error.h"
#include "retarget/method/vector_curve_builder.h"

namespace {

using crowd::retarget::CurveRecorder;
using crowd::retarget::StandardModel;

StandardModel arm2() { return {"arm2", "arm", {0.3f, 0.25f}}; }

TEST(CurveRecorder, ReachableTargetsMoveTheEffectorThereExactly) {
  const glm::vec3 root(4, 1.4f, -2);
  CurveRecorder recorder(arm2(), root);
  EXPECT_FLOAT_EQ(recorder.max_reach(), 0.55f);
  // arm2's elbow hinge stops at 170°: the least reach is the law of cosines there, not |l1 − l2|.
  EXPECT_NEAR(recorder.min_reach(), std::sqrt(0.09f + 0.0625f + 0.15f * std::cos(170.0f * 3.14159265f / 180.0f)), 1e-6f);
  for (const glm::vec3 offset : {glm::vec3(0.3f, 0.2f, 0), glm::vec3(-0.1f, -0.4f, 0), glm::vec3(0.0f, 0.54f, 0)}) {
    ASSERT_TRUE(recorder.drive(root + offset));
    const auto& joints = recorder.joints();
    ASSERT_EQ(joints.size(), 3u);
    EXPECT_LT(glm::length(joints.back() - (root + offset)), 1e-5f);
    EXPECT_EQ(joints.front(), root) << "the chain root stays";
    EXPECT_NEAR(glm::length(joints[1] - joints[0]), 0.3f, 1e-5f);
    EXPECT_NEAR(glm::length(joints[2] - joints[1]), 0.25f, 1e-5f);
    // The elbow bends in the plane toward the chain's pole (arm2: −Y).
    EXPECT_NEAR(joints[1].z, root.z, 1e-5f);
  }
}

TEST(CurveRecorder, TargetsOffThePlaneAreProjectedOntoIt) {
  const glm::vec3 root(0, 1.4f, 0);
  CurveRecorder recorder(arm2(), root);
  ASSERT_TRUE(recorder.drive(root + glm::vec3(0.2f, 0.1f, 0.7f)));
  EXPECT_LT(glm::length(recorder.joints().back() - (root + glm::vec3(0.2f, 0.1f, 0.0f))), 1e-5f);
}

TEST(CurveRecorder, UnreachableTargetsMoveNothingAndAreNotRecorded) {
  const glm::vec3 root(0, 1.4f, 0);
  CurveRecorder recorder(arm2(), root);
  ASSERT_TRUE(recorder.drive(root + glm::vec3(0.3f, 0.1f, 0)));
  const auto before = recorder.joints();
  EXPECT_FALSE(recorder.drive(root + glm::vec3(0.6f, 0.0f, 0))) << "beyond the reach";
  EXPECT_FALSE(recorder.drive(root + glm::vec3(0.01f, 0.01f, 0))) << "inside the unreachable core";
  EXPECT_EQ(recorder.joints(), before);
  recorder.begin();
  EXPECT_TRUE(recorder.sample(root + glm::vec3(0.3f, 0.0f, 0), 0.0f));
  EXPECT_FALSE(recorder.sample(root + glm::vec3(0.9f, 0.0f, 0), 0.1f));
  EXPECT_FALSE(recorder.sample(root + glm::vec3(0.3005f, 0.0f, 0), 0.2f)) << "moved less than kMinStep";
  EXPECT_EQ(recorder.samples().size(), 1u);
}

TEST(CurveRecorder, ARecordingIsARawCurveInTheChainRootFrameFromTimeZero) {
  const glm::vec3 root(-3, 1.4f, 5);
  CurveRecorder recorder(arm2(), root);
  recorder.begin();
  EXPECT_TRUE(recorder.recording());
  for (int i = 0; i < 40; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / 40.0f;
    recorder.sample(root + 0.35f * glm::vec3(std::cos(a), std::sin(a), 0.0f), 10.0f + static_cast<float>(i) / 30.0f);
  }
  const auto curve = recorder.end();
  EXPECT_FALSE(recorder.recording());
  ASSERT_EQ(curve.points.size(), 40u);
  EXPECT_EQ(curve.dimension, 3);
  EXPECT_FALSE(curve.closed);
  EXPECT_EQ(curve.model.skeleton, "arm2");
  EXPECT_FLOAT_EQ(curve.times.front(), 0.0f);
  for (std::size_t i = 0; i < curve.points.size(); ++i) {
    EXPECT_NEAR(glm::length(curve.points[i]), 0.35f, 1e-5f) << "chain-root frame, whatever the root";
    EXPECT_EQ(curve.points[i].z, 0.0f);
    if (i > 0) {
      EXPECT_GT(curve.times[i], curve.times[i - 1]);
    }
  }
  // It vectorizes into a stored curve on a plane.
  crowd::retarget::VectorCurveOptions options;
  options.vectorize.distance = 0.01f;
  const auto built = crowd::retarget::build_vector_curve(curve, options);
  EXPECT_EQ(built.curve.surface.kind, crowd::retarget::SurfaceKind::Plane);
  EXPECT_GE(built.curve.vertices.size(), 8u);
}

TEST(CurveRecorder, TooShortARecordingIsRefusedAndDropped) {
  CurveRecorder recorder(arm2(), glm::vec3(0, 1.4f, 0));
  recorder.begin();
  recorder.sample(glm::vec3(0.3f, 1.4f, 0), 0.0f);
  recorder.sample(glm::vec3(0.3f, 1.5f, 0), 0.1f);
  EXPECT_THROW(recorder.end(), crowd::retarget::InputError);
  EXPECT_TRUE(recorder.samples().empty());
}

TEST(CurveRecorder, AModelItCannotBuildIsAnInputError) {
  EXPECT_THROW(CurveRecorder({"octopus", "arm", {0.3f}}, glm::vec3(0)), crowd::retarget::InputError);
  EXPECT_THROW(CurveRecorder({"arm2", "leg", {0.3f, 0.25f}}, glm::vec3(0)), crowd::retarget::InputError);
  EXPECT_THROW(CurveRecorder({"arm2", "arm", {0.3f}}, glm::vec3(0)), crowd::retarget::InputError);
}

}  // namespace
