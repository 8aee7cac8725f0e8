// What the glTF loader rejects: each broken file differs from a good one in one thing, and the
// message names the file and what was expected.
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "assets/gltf_character.h"
#include "retarget/scene/input_error.h"
#include "tests/assets/gltf_test_model.h"

namespace crowd::assets {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::add_accessor;
using testing::chain_character;
using testing::write_glb;

std::string load_error(const std::filesystem::path& path, float units = 1.0f) {
  try {
    (void)load_gltf_character(path, units);
  } catch (const retarget::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(GltfCharacterErrors, TheGoodFileTheOthersBreakLoads) {
  EXPECT_EQ(load_error(write_glb(chain_character(3), "good.glb")), "no error");
}

TEST(GltfCharacterErrors, NotGltf) {
  const std::filesystem::path path = write_glb(chain_character(2), "text.gltf");
  std::ofstream(path) << "joints: 3\n";
  EXPECT_THAT(load_error(path), AllOf(HasSubstr(path.string() + ": expected a glTF 2.0 file"), HasSubstr("parse error")));
  const std::filesystem::path truncated = write_glb(chain_character(2), "truncated.glb");
  std::filesystem::resize_file(truncated, 40);
  EXPECT_THAT(load_error(truncated), HasSubstr(truncated.string() + ": expected a glTF 2.0 file"));
  EXPECT_THAT(load_error(truncated.parent_path() / "absent.glb"), HasSubstr("absent.glb: cannot open the file"));
}

TEST(GltfCharacterErrors, NoSkinOrNoSkinnedMesh) {
  tinygltf::Model model = chain_character(2);
  model.skins.clear();
  model.nodes[0].skin = -1;
  const auto path = write_glb(model, "no_skin.glb");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": expected a skinned character, got a file with no skin"));
  tinygltf::Model unused = chain_character(2);
  unused.nodes[0].skin = -1;
  const auto unused_path = write_glb(unused, "unused_skin.glb");
  EXPECT_THAT(load_error(unused_path), HasSubstr(unused_path.string() + ": expected a node with both a mesh and a skin"));
}

TEST(GltfCharacterErrors, APrimitiveThatIsNotTriangles) {
  tinygltf::Model model = chain_character(3);
  model.meshes[0].primitives[0].mode = TINYGLTF_MODE_LINE;
  const auto path = write_glb(model, "lines.glb");
  EXPECT_THAT(load_error(path),
              HasSubstr(path.string() + ": mesh 0 primitive 0: expected mode TRIANGLES (4), got mode 1"));
}

TEST(GltfCharacterErrors, AnIndexOutOfRange) {
  tinygltf::Model model = chain_character(3);
  model.meshes[0].primitives[0].indices =
      add_accessor(model, std::vector<std::uint16_t>{0, 1, 3}, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
  const auto path = write_glb(model, "index.glb");
  EXPECT_THAT(load_error(path),
              HasSubstr(path.string() + ": mesh 0 primitive 0: index 3 (indices[2]) is out of range: the primitive has 3 vertices"));
}

TEST(GltfCharacterErrors, AJointIndexOutOfRange) {
  tinygltf::Model model = chain_character(3);
  model.meshes[0].primitives[0].attributes["JOINTS_0"] = add_accessor(
      model, std::vector<std::uint8_t>{0, 0, 0, 0, 1, 0, 0, 0, 3, 0, 0, 0}, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE);
  const auto path = write_glb(model, "joint.glb");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": mesh 0 primitive 0: vertex 2: joint index 3 is out of range: the skin has 3 joints"));
}

TEST(GltfCharacterErrors, MoreThan64Joints) {
  EXPECT_EQ(load_error(write_glb(chain_character(64), "64.glb")), "no error");
  const auto path = write_glb(chain_character(65), "65.glb");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": skin 0: expected at most 64 joints (the GPU crowd's limit), got 65"));
}

TEST(GltfCharacterErrors, MissingOrMistypedAttributes) {
  tinygltf::Model no_weights = chain_character(3);
  no_weights.meshes[0].primitives[0].attributes.erase("WEIGHTS_0");
  const auto path = write_glb(no_weights, "no_weights.glb");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": mesh 0 primitive 0: expected JOINTS_0 and WEIGHTS_0"));

  tinygltf::Model vec2 = chain_character(3);
  vec2.meshes[0].primitives[0].attributes["POSITION"] =
      add_accessor(vec2, std::vector<float>{0, 1, 0, 2, 0, 3}, TINYGLTF_TYPE_VEC2, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const auto vec2_path = write_glb(vec2, "vec2.glb");
  EXPECT_THAT(load_error(vec2_path), HasSubstr(vec2_path.string() + ": POSITION of mesh 0 primitive 0 (accessor "));
  EXPECT_THAT(load_error(vec2_path), HasSubstr("expected VEC3 elements, got VEC2"));

  tinygltf::Model short_normals = chain_character(3);
  short_normals.meshes[0].primitives[0].attributes["NORMAL"] =
      add_accessor(short_normals, std::vector<float>{0, 1, 0}, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const auto normals_path = write_glb(short_normals, "normals.glb");
  EXPECT_THAT(load_error(normals_path),
              HasSubstr(normals_path.string() + ": mesh 0 primitive 0: NORMAL has 1 elements, expected one per vertex (POSITION has 3)"));
}

TEST(GltfCharacterErrors, WeightsSummingToZero) {
  tinygltf::Model model = chain_character(3);
  model.meshes[0].primitives[0].attributes["WEIGHTS_0"] =
      add_accessor(model, std::vector<float>(12, 0.0f), TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const auto path = write_glb(model, "zero_weights.glb");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": mesh 0 primitive 0: vertex 0: expected WEIGHTS_0 summing to more than 0"));
}

TEST(GltfCharacterErrors, NegativeWeights) {
  tinygltf::Model model = chain_character(3);
  model.meshes[0].primitives[0].attributes["WEIGHTS_0"] = add_accessor(
      model, std::vector<float>{1.5f, -0.5f, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, TINYGLTF_TYPE_VEC4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const auto path = write_glb(model, "negative_weights.glb");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": mesh 0 primitive 0: vertex 0: expected WEIGHTS_0 of at least 0, got -0.5"));
}

TEST(GltfCharacterErrors, AnAccessorCountPastAnyCharacterIsRefusedBeforeAllocating) {
  // No buffer view: zeros of `count` elements, which a hostile count would make enormous (or,
  // times 4 components, wrap round to a small allocation that sparse values then overrun).
  for (const std::size_t count : {std::size_t{1} << 62, std::size_t{100000000000}}) {
    tinygltf::Model model = chain_character(3);
    const int weights = model.meshes[0].primitives[0].attributes["WEIGHTS_0"];
    model.accessors[static_cast<std::size_t>(weights)].bufferView = -1;
    model.accessors[static_cast<std::size_t>(weights)].count = count;
    const auto path = write_glb(model, "huge_count.glb");
    EXPECT_THAT(load_error(path), AllOf(HasSubstr(path.string()), HasSubstr("expected at most 16777216 elements")));
  }
}

TEST(GltfCharacterErrors, TooFewInverseBindMatrices) {
  tinygltf::Model model = chain_character(3);
  model.skins[0].inverseBindMatrices = add_accessor(
      model, std::vector<float>{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, TINYGLTF_TYPE_MAT4, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const auto path = write_glb(model, "ibm.glb");
  EXPECT_THAT(load_error(path), HasSubstr(path.string() + ": skin 0: expected an inverse bind matrix per joint (3), got 1"));
}

TEST(GltfCharacterErrors, UnitsNotPositive) {
  const auto path = write_glb(chain_character(2), "units.glb");
  EXPECT_THAT(load_error(path, 0.0f), HasSubstr(path.string() + ": expected units (metres per file unit) finite and > 0, got 0"));
}

}  // namespace
}  // namespace crowd::assets
