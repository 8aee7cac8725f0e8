#include "assets/gltf_character.h"

#include <cmath>
#include <fstream>

#include <tiny_gltf.h>

#include "assets/gltf_mesh.h"
#include "assets/gltf_nodes.h"
#include "assets/gltf_skin.h"
#include "assets/gltf_texture.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/text_file.h"

namespace crowd::assets {
namespace {

using retarget::InputError;

// A .glb starts with the magic "glTF"; anything else is tried as JSON (.gltf), whatever the name.
bool is_binary_gltf(const std::filesystem::path& path, const std::string& source) {
  retarget::check_input_file(path, "glTF file");  // a FIFO or device would hang or never end
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(source + ": cannot open the file");
  char magic[4] = {};
  file.read(magic, sizeof magic);
  return file.gcount() == 4 && std::string(magic, 4) == "glTF";
}

tinygltf::Model load_model(const std::filesystem::path& path, const std::string& source) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  const bool ok = is_binary_gltf(path, source) ? loader.LoadBinaryFromFile(&model, &error, &warning, path.string())
                                               : loader.LoadASCIIFromFile(&model, &error, &warning, path.string());
  if (!ok) {
    std::string message = source;
    message.append(": expected a glTF 2.0 file (.glb or .gltf), got one tinygltf cannot read: ");
    message.append(error.empty() ? warning : error);
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    throw InputError(message);
  }
  return model;
}

// The skin of the first node that has a mesh and a skin, and every node with a mesh bound to it.
struct SkinnedNodes {
  int skin = -1;
  std::vector<int> mesh_nodes;
};

SkinnedNodes find_skinned_nodes(const tinygltf::Model& model, const std::string& source) {
  if (model.skins.empty()) throw InputError(source + ": expected a skinned character, got a file with no skin");
  SkinnedNodes found;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    if (node.mesh < 0 || node.skin < 0) continue;
    if (static_cast<std::size_t>(node.skin) >= model.skins.size())
      throw InputError(source + ": node " + std::to_string(n) + ": skin " + std::to_string(node.skin) + " does not exist (" +
                       std::to_string(model.skins.size()) + " skins)");
    if (found.skin < 0) found.skin = node.skin;
    if (node.skin == found.skin) found.mesh_nodes.push_back(static_cast<int>(n));
  }
  if (found.skin < 0)
    throw InputError(source + ": expected a node with both a mesh and a skin, got " + std::to_string(model.skins.size()) +
                     " skin(s) that no mesh node uses");
  return found;
}

}  // namespace

GltfCharacter load_gltf_character(const std::filesystem::path& path, float units) {
  const std::string source = path.string();
  if (!(units > 0.0f) || !std::isfinite(units))
    throw InputError(source + ": expected units (metres per file unit) finite and > 0, got " + std::to_string(units));
  const tinygltf::Model model = load_model(path, source);
  const NodePose pose = default_node_pose(model, source);
  const SkinnedNodes skinned = find_skinned_nodes(model, source);
  GltfSkin skin = read_gltf_skin(model, skinned.skin, pose, units, path.stem().string(), source);
  GltfMesh mesh = read_gltf_mesh(model, skinned.mesh_nodes, skin, units, source);
  if (mesh.indices.empty()) throw InputError(source + ": expected triangles in the skinned mesh, got none");

  GltfCharacter character;
  character.skeleton = std::move(skin.skeleton);
  character.joint_nodes = std::move(skin.joint_nodes);
  character.rest_positions = std::move(skin.rest_positions);
  character.vertices = std::move(mesh.vertices);
  character.indices = std::move(mesh.indices);
  character.base_color_texture = read_base_color_texture(model, mesh.textured_material, source);
  character.source = source;
  return character;
}

}  // namespace crowd::assets
