#include "assets/kind_assets.h"

#include <cmath>
#include <memory>
#include <numbers>

#include <glm/gtc/quaternion.hpp>

#include "assets/bvh_skeleton.h"

namespace crowd::assets {
namespace {

// Turns a model that faces `facing_deg` (about +Y from +Z) to face +Z: every rest offset, and the
// mesh's vertices and normals, by −facing about +Y. Rest rotations stay identity.
glm::quat facing_turn(float facing_deg) {
  return glm::angleAxis(-facing_deg * std::numbers::pi_v<float> / 180.0f, glm::vec3(0.0f, 1.0f, 0.0f));
}

void turn_skeleton(retarget::Skeleton& skeleton, const glm::quat& turn) {
  for (auto& joint : skeleton.joints) joint.rest_offset = turn * joint.rest_offset;
}

}  // namespace

void register_kind_assets() {
  retarget::register_kind_asset_loader("bvh", [](const std::filesystem::path& path, const retarget::KindAssetOptions& options) {
    auto asset = std::make_shared<BvhKindAsset>();
    asset->scheme = "bvh";
    asset->path = path;
    asset->motion = load_bvh(path);
    asset->units = options.units.value_or(default_bvh_units(asset->motion));
    asset->facing_deg = options.facing_deg;
    asset->skeleton = bvh_skeleton(asset->motion, asset->units, path.stem().string());
    if (options.facing_deg != 0.0f) turn_skeleton(asset->skeleton, facing_turn(options.facing_deg));
    return std::shared_ptr<const retarget::KindAsset>(std::move(asset));
  });
  retarget::register_kind_asset_loader("gltf", [](const std::filesystem::path& path, const retarget::KindAssetOptions& options) {
    auto asset = std::make_shared<GltfKindAsset>();
    asset->scheme = "gltf";
    asset->path = path;
    asset->units = options.units.value_or(1.0f);
    asset->facing_deg = options.facing_deg;
    asset->character = load_gltf_character(path, asset->units);
    if (options.facing_deg != 0.0f) {
      const glm::quat turn = facing_turn(options.facing_deg);
      turn_skeleton(asset->character.skeleton, turn);
      for (auto& p : asset->character.rest_positions) p = turn * p;
      for (auto& v : asset->character.vertices) {
        v.position = turn * v.position;
        v.normal = turn * v.normal;
      }
    }
    asset->skeleton = asset->character.skeleton;
    return std::shared_ptr<const retarget::KindAsset>(std::move(asset));
  });
}

}  // namespace crowd::assets
