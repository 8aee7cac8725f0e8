#include "assets/gltf_texture.h"

#include "retarget/scene/input_error.h"

namespace crowd::assets {

TextureRgba8 read_base_color_texture(const tinygltf::Model& model, int material, const std::string& source) {
  using retarget::InputError;
  TextureRgba8 texture;
  if (material < 0) return texture;
  const int texture_index = model.materials[static_cast<std::size_t>(material)].pbrMetallicRoughness.baseColorTexture.index;
  if (texture_index < 0) return texture;
  std::string where = source;
  where.append(": material ").append(std::to_string(material)).append(" base colour texture ").append(std::to_string(texture_index));
  if (static_cast<std::size_t>(texture_index) >= model.textures.size()) throw InputError(where + ": does not exist");
  const int image_index = model.textures[static_cast<std::size_t>(texture_index)].source;
  if (image_index < 0 || static_cast<std::size_t>(image_index) >= model.images.size())
    throw InputError(where + ": image " + std::to_string(image_index) + " does not exist");
  const tinygltf::Image& image = model.images[static_cast<std::size_t>(image_index)];
  where.append(" (image ").append(std::to_string(image_index)).append(")");
  if (image.component < 1 || image.component > 4 || (image.bits != 8 && image.bits != 16))
    throw InputError(where + ": expected 1 to 4 channels of 8 or 16 bits, got " + std::to_string(image.component) +
                     " channels of " + std::to_string(image.bits) + " bits");
  const auto channels = static_cast<std::size_t>(image.component);
  const std::size_t bytes_per_channel = image.bits == 16 ? 2 : 1;
  // 8192 is within every Vulkan device's image limit that matters here and far past what a
  // crowd character needs; a larger image is refused before it is copied or uploaded.
  constexpr int kMaxSide = 8192;
  if (image.width > kMaxSide || image.height > kMaxSide)
    throw InputError(where + ": expected a texture of at most " + std::to_string(kMaxSide) + " x " + std::to_string(kMaxSide) +
                     " pixels, got " + std::to_string(image.width) + " x " + std::to_string(image.height));
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.width <= 0 || image.height <= 0 || image.image.size() != pixels * channels * bytes_per_channel)
    throw InputError(where + ": expected decoded pixels (" + std::to_string(image.width) + " x " + std::to_string(image.height) +
                     "), got " + std::to_string(image.image.size()) + " bytes");

  texture.width = image.width;
  texture.height = image.height;
  texture.pixels.resize(pixels * 4);
  // A 16-bit channel's high byte (little-endian, as stb_image returns it) is its 8-bit value;
  // grey fills red, green and blue; a missing alpha is opaque.
  const auto channel = [&](std::size_t pixel, std::size_t c) {
    return image.image[(pixel * channels + c) * bytes_per_channel + bytes_per_channel - 1];
  };
  for (std::size_t p = 0; p < pixels; ++p) {
    const bool grey = channels < 3;
    for (std::size_t c = 0; c < 3; ++c) texture.pixels[p * 4 + c] = channel(p, grey ? 0 : c);
    const bool has_alpha = channels == 2 || channels == 4;
    texture.pixels[p * 4 + 3] = has_alpha ? channel(p, channels - 1) : std::uint8_t{255};
  }
  return texture;
}

}  // namespace crowd::assets
