// Fuzz target: the glTF character reader (assets/gltf_character.h), .glb and .gltf alike (it tells
// them apart by their first bytes). The reader takes a path, so each input is written to a file
// of its own folder in /dev/shm (memory; the temporary folder where there is none), which also
// keeps a .gltf's relative buffer and image paths from reaching anything but that folder.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "assets/gltf_character.h"
#include "tests/fuzz/fuzz_support.h"
#include "tests/fuzz/skeleton_contract.h"

namespace {

namespace fs = std::filesystem;

class InputFile {
 public:
  InputFile() {
    std::error_code error;
    const fs::path shm("/dev/shm");
    const fs::path base = fs::is_directory(shm, error) ? shm : fs::temp_directory_path();
    folder_ = base / ("crowd-fuzz-gltf-" + std::to_string(::getpid()));
    fs::create_directories(folder_);
    path_ = folder_ / "character.glb";
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile() {
    std::error_code error;
    fs::remove_all(folder_, error);
  }

  const fs::path& write(const std::uint8_t* data, std::size_t size) const {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) crowd::fuzz::broken("cannot write " + path_.string());
    return path_;
  }

 private:
  fs::path folder_;
  fs::path path_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace crowd;
  static const InputFile file;
  const fs::path& path = file.write(data, size);
  const auto character = fuzz::parsed([&] { return assets::load_gltf_character(path); });
  if (!character) return 0;
  fuzz::check_skeleton(character->skeleton, "load_gltf_character");
  // The header's promises to the renderer: indices and joint indices in range, weights summing to 1.
  const std::size_t vertices = character->vertices.size();
  const std::size_t joints = character->skeleton.joints.size();
  if (character->indices.size() % 3 != 0) fuzz::broken("load_gltf_character gave a partial triangle");
  for (const std::uint32_t index : character->indices)
    if (index >= vertices) fuzz::broken("load_gltf_character gave a vertex index out of range");
  for (const assets::SkinnedVertex& vertex : character->vertices) {
    for (const std::uint8_t joint : vertex.joints)
      if (joint >= joints) fuzz::broken("load_gltf_character gave a joint index out of range");
    const float sum = vertex.weights.x + vertex.weights.y + vertex.weights.z + vertex.weights.w;
    if (!(std::abs(sum - 1.0f) < 1e-3f)) fuzz::broken("load_gltf_character gave weights that do not sum to 1");
  }
  if (character->rest_positions.size() != joints || character->joint_nodes.size() != joints)
    fuzz::broken("load_gltf_character gave per-joint lists of different lengths");
  const assets::TextureRgba8& texture = character->base_color_texture;
  if (texture.pixels.size() != static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height) * 4)
    fuzz::broken("load_gltf_character gave a texture whose pixels do not fill it");
  return 0;
}
