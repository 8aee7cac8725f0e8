// A glTF material's base colour texture as RGBA8 pixels (assets/gltf_character.h): the image
// tinygltf decoded (PNG or JPEG, through stb_image), whatever its channel count and depth.
#pragma once
#include <string>

#include <tiny_gltf.h>

#include "assets/gltf_character.h"

namespace crowd::assets {

// Material `material`'s base colour texture; none (width 0) when it has no texture. Throws
// InputError (naming `source`) on a texture or image that does not exist or was not decoded,
// or a layout other than 1 to 4 channels of 8 or 16 bits.
TextureRgba8 read_base_color_texture(const tinygltf::Model& model, int material, const std::string& source);

}  // namespace crowd::assets
