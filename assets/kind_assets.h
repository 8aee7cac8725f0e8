// The "bvh:" and "gltf:" skeletons of a scene's kinds (retarget/scene/kind_asset.h): this room's readers,
// registered with retarget's registry. What each keeps besides the skeleton: a BVH its motion, a
// glTF character its mesh, for the renderer and the exporters.
#pragma once
#include "assets/bvh.h"
#include "assets/gltf_character.h"
#include "retarget/scene/kind_asset.h"

namespace crowd::assets {

struct BvhKindAsset : retarget::KindAsset {
  BvhMotion motion;
};

struct GltfKindAsset : retarget::KindAsset {
  GltfCharacter character;
};

// Registers both readers; call once before reading scenes (the `crowd` command does at start).
// "bvh": units default to default_bvh_units; "gltf": to 1 (glTF's metres).
void register_kind_assets();

}  // namespace crowd::assets
