// A rigged, skinned glTF 2.0 character (.glb or .gltf) as the crowd uses it: its skin's joints as a
// skeleton (retarget/scene/skeleton.h) and its mesh, bound to that skeleton, in the character frame.
//
// Frames: the glTF scene is posed in its default node transforms (the rest pose), with every
// ancestor's transform applied (a Z-up file's root matrix included), then scaled by `units`
// (metres per file unit). The skeleton's rest offsets are the differences of those world joint
// positions, so its rest rotations are identity (the skeleton's contract); the mesh's vertices
// are the bind-pose vertices skinned into that same rest pose. A vertex then follows its joints
// as p_j + R_j · s_j (v − rest_j), for each joint's posed position p_j, rotation R_j relative to
// rest, and bone scale s_j, blended by its weights (linear blend skinning); rest_j is
// `rest_positions[j]`, which equals skeleton.rest_positions()[j].
//
// The character frame is the file's world frame, unrotated and unshifted: glTF's +Y up and
// front +Z, the file's origin as the character's origin on the ground. Nothing is turned or
// moved to fix a file that breaks glTF's convention; a scene turns such a character with its
// heading. Of the sample characters, CesiumMan faces +X (his right arm toward +Z); RiggedSimple's
// cylinder straddles the ground (y from −4.6 to 4.6 units); the Fox is in centimetres (units 0.01).
//
// Joints: the skin's, in an order where parents precede children (the skin's own order when it
// already is one), named by their node names; a node without a name, or with the name of a joint
// before it, is called "node<index>" (CesiumMan's are), or "node<index>_2" (_3, ...) when a joint
// before it has that name already. A joint whose parent node is not a joint of the skin hangs off
// the nearest ancestor that is; one with no such ancestor (a second root) hangs off the first
// joint, which is the root. Joint radii for the capsule levels of detail are a tenth of the
// longest bone meeting at the joint (the root's offset from the origin is not a bone), at least
// 1 cm. The skeleton has no chains: a scene names the chains it drives
// (scenes/README.md).
//
// The mesh: every primitive of the mesh nodes bound to the first skinned mesh node's skin (mode
// TRIANGLES; others are an error), merged: POSITION, NORMAL (when absent, computed flat: each
// triangle then gets three vertices of its own), TEXCOORD_0 (zero when absent), JOINTS_0 and
// WEIGHTS_0 (normalised to sum to 1; remapped from skin joint indices to skeleton joint indices;
// JOINTS_1/WEIGHTS_1 are ignored), indices (generated when absent), the base colour factor of each
// primitive's material (per vertex) and the base colour texture of the first material that has
// one, decoded to RGBA8 (sampled with TEXCOORD_0 whatever its texCoord says). A skin without
// inverse bind matrices is bound in its joints' own frames (the spec's identity default).
// Errors (InputError naming the file and what is wrong): not glTF, no skin, no skinned mesh,
// a primitive without POSITION, JOINTS_0 or WEIGHTS_0, an accessor of an unexpected type or
// count, indices or joint indices out of range, weights that sum to 0, fewer inverse bind
// matrices than joints, more than 64 joints (the GPU crowd's limit), units not finite and > 0.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "retarget/scene/skeleton.h"

namespace crowd::assets {

struct SkinnedVertex {
  glm::vec3 position{0.0f};  // m, character frame, rest pose
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 uv{0.0f};
  glm::vec4 color{1.0f};     // the material's base colour factor, linear RGBA
  std::array<std::uint8_t, 4> joints{0, 0, 0, 0};  // skeleton joint indices
  glm::vec4 weights{1.0f, 0.0f, 0.0f, 0.0f};       // sum 1
};

struct TextureRgba8 {
  int width = 0, height = 0;          // 0: none
  std::vector<std::uint8_t> pixels;   // width × height × 4, rows top to bottom, sRGB-encoded
};

struct GltfCharacter {
  retarget::Skeleton skeleton;
  std::vector<int> joint_nodes;            // per skeleton joint, its glTF node index
  std::vector<glm::vec3> rest_positions;   // per skeleton joint, m, character frame: rest_j above
  std::vector<SkinnedVertex> vertices;
  std::vector<std::uint32_t> indices;      // triangles
  TextureRgba8 base_color_texture;
  std::string source;                      // the file, for messages
};

GltfCharacter load_gltf_character(const std::filesystem::path& path, float units = 1.0f);

}  // namespace crowd::assets
