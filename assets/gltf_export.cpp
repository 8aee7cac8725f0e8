// The crowd as one binary glTF: meshes per kind, then per character its joint nodes, skin, mesh
// node and animation, all data in the one binary chunk (glTF 2.0 spec §3.6, §3.7.3, §3.11).
#include <sstream>
#include <stdexcept>

#include <glm/geometric.hpp>
#include <tiny_gltf.h>

#include "assets/animation_export.h"
#include "assets/gltf_export_mesh.h"

namespace crowd::assets {
namespace {

// Appends arrays to buffer 0, one buffer view each, and describes them with accessors.
class BufferWriter {
 public:
  explicit BufferWriter(tinygltf::Model& model) : model_(model) { model_.buffers.emplace_back(); }

  // A view over `count` elements of `element_size` bytes; target 0 for none (animation data,
  // inverse bind matrices), else TINYGLTF_TARGET_ARRAY_BUFFER or ..._ELEMENT_ARRAY_BUFFER.
  int add_view(const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    data.resize((data.size() + 3) / 4 * 4);  // every component type here is at most 4 bytes
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();
    view.byteLength = size;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(bytes);
    data.insert(data.end(), begin, begin + size);
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  int add_accessor(int view, std::size_t byte_offset, int component_type, int type, std::size_t count) {
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.byteOffset = byte_offset;
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

  template <typename T>
  int add(const std::vector<T>& values, int component_type, int type, int target = 0) {
    return add_accessor(add_view(values.data(), values.size() * sizeof(T), target), 0, component_type, type,
                        values.size());
  }

  tinygltf::Accessor& accessor(int index) { return model_.accessors[static_cast<std::size_t>(index)]; }

 private:
  tinygltf::Model& model_;
};

std::vector<double> to_doubles(glm::vec3 v) { return {v.x, v.y, v.z}; }
std::vector<double> to_doubles(glm::quat q) { return {q.x, q.y, q.z, q.w}; }

// POSITION accessors must state their bounds (spec §3.7.2.1).
void set_bounds(tinygltf::Accessor& accessor, const std::vector<glm::vec3>& positions) {
  glm::vec3 low = positions.empty() ? glm::vec3(0.0f) : positions.front(), high = low;
  for (const glm::vec3& p : positions) {
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  accessor.minValues = to_doubles(low);
  accessor.maxValues = to_doubles(high);
}

int add_kind_mesh(tinygltf::Model& model, BufferWriter& buffer, const retarget::KindSpec& kind) {
  const ExportMesh mesh = kind_export_mesh(kind);
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  const int positions = buffer.add(mesh.positions, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                   TINYGLTF_TARGET_ARRAY_BUFFER);
  set_bounds(buffer.accessor(positions), mesh.positions);
  primitive.attributes["POSITION"] = positions;
  primitive.attributes["NORMAL"] =
      buffer.add(mesh.normals, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (!mesh.uvs.empty())
    primitive.attributes["TEXCOORD_0"] =
        buffer.add(mesh.uvs, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (!mesh.colors.empty())
    primitive.attributes["COLOR_0"] =
        buffer.add(mesh.colors, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["JOINTS_0"] = buffer.add(mesh.joints, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                                                TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.attributes["WEIGHTS_0"] =
      buffer.add(mesh.weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, TINYGLTF_TARGET_ARRAY_BUFFER);
  primitive.indices = buffer.add(mesh.indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                 TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);

  // A glTF character's colours are in COLOR_0, which the base colour multiplies; the boxes get a
  // light grey that shading reads well on.
  tinygltf::Material material;
  material.name = kind.name;
  const double grey = mesh.colors.empty() ? 0.8 : 1.0;
  material.pbrMetallicRoughness.baseColorFactor = {grey, grey, grey, 1.0};
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  model.materials.push_back(material);
  primitive.material = static_cast<int>(model.materials.size()) - 1;

  tinygltf::Mesh out;
  out.name = kind.name;
  out.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(out));
  return static_cast<int>(model.meshes.size()) - 1;
}

// Joint j's inverse bind matrix, scale(s_j) · translate(−rest_j), column-major.
void append_inverse_bind(std::vector<float>& out, glm::vec3 rest, float s) {
  const glm::vec3 t = -s * rest;
  const float m[16] = {s, 0, 0, 0, 0, s, 0, 0, 0, 0, s, 0, t.x, t.y, t.z, 1};
  out.insert(out.end(), m, m + 16);
}

void add_character(tinygltf::Model& model, BufferWriter& buffer, const retarget::Skeleton& skeleton,
                   const CharacterTrack& track, const CrowdClip& clip, int mesh, int times) {
  const std::size_t n = skeleton.joints.size();
  const std::size_t frames = clip.frames.size();
  if (track.rest_offsets.size() != n || track.bone_scales.size() != n || track.root_positions.size() != frames ||
      track.local_rotations.size() != frames * n)
    throw std::invalid_argument("crowd_glb: a track does not fit its kind's skeleton and the clip");
  const int first = static_cast<int>(model.nodes.size());
  const glm::quat heading = glm::angleAxis(track.yaw, glm::vec3(0.0f, 1.0f, 0.0f));
  for (std::size_t j = 0; j < n; ++j) {
    tinygltf::Node node;
    node.name = track.name + "/" + skeleton.joints[j].name;
    if (j == 0) {
      node.translation = to_doubles(track.placement + heading * track.rest_offsets[0]);
      node.rotation = to_doubles(heading);
    } else {
      node.translation = to_doubles(track.rest_offsets[j]);
    }
    model.nodes.push_back(std::move(node));
  }
  for (std::size_t j = 1; j < n; ++j)
    model.nodes[static_cast<std::size_t>(first + skeleton.joints[j].parent)].children.push_back(first +
                                                                                              static_cast<int>(j));

  const std::vector<glm::vec3> rest = skeleton.rest_positions();
  const std::vector<int> scale_joints = skin_scale_joints(skeleton);
  std::vector<float> inverse_binds;
  tinygltf::Skin skin;
  skin.name = track.name;
  skin.skeleton = first;
  for (std::size_t j = 0; j < n; ++j) {
    skin.joints.push_back(first + static_cast<int>(j));
    append_inverse_bind(inverse_binds, rest[j], track.bone_scales[static_cast<std::size_t>(scale_joints[j])]);
  }
  skin.inverseBindMatrices =
      buffer.add_accessor(buffer.add_view(inverse_binds.data(), inverse_binds.size() * sizeof(float), 0), 0,
                          TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, n);
  model.skins.push_back(std::move(skin));

  tinygltf::Node body;
  body.name = track.name;
  body.mesh = mesh;
  body.skin = static_cast<int>(model.skins.size()) - 1;
  model.nodes.push_back(std::move(body));
  model.scenes[0].nodes.push_back(first);
  model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()) - 1);

  // One view per character: the root's translations, then each joint's rotations.
  std::vector<float> values;
  values.reserve(frames * (3 + 4 * n));
  for (const glm::vec3& p : track.root_positions) values.insert(values.end(), {p.x, p.y, p.z});
  for (std::size_t j = 0; j < n; ++j) {
    glm::quat previous(1.0f, 0.0f, 0.0f, 0.0f);
    for (std::size_t f = 0; f < frames; ++f) {
      glm::quat q = track.local_rotations[f * n + j];
      if (f > 0 && glm::dot(q, previous) < 0.0f) q = -q;
      values.insert(values.end(), {q.x, q.y, q.z, q.w});
      previous = q;
    }
  }
  const int view = buffer.add_view(values.data(), values.size() * sizeof(float), 0);
  tinygltf::Animation animation;
  animation.name = track.name;
  const auto add_channel = [&](std::size_t byte_offset, int type, int node, const char* path) {
    tinygltf::AnimationSampler sampler;
    sampler.input = times;
    sampler.output = buffer.add_accessor(view, byte_offset, TINYGLTF_COMPONENT_TYPE_FLOAT, type, frames);
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
  };
  add_channel(0, TINYGLTF_TYPE_VEC3, first, "translation");
  for (std::size_t j = 0; j < n; ++j)
    add_channel((3 * frames + 4 * frames * j) * sizeof(float), TINYGLTF_TYPE_VEC4, first + static_cast<int>(j),
                "rotation");
  model.animations.push_back(std::move(animation));
}

}  // namespace

std::vector<unsigned char> crowd_glb(const retarget::Scene& scene, const CrowdClip& clip) {
  if (clip.frames.empty()) throw std::invalid_argument("crowd_glb: no frames");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "VectorCrowd (crowd render --export-gltf)";
  model.scenes.emplace_back();
  model.scenes[0].name = scene.name;
  model.defaultScene = 0;
  BufferWriter buffer(model);

  // Keyframe times as the GPU and the CPU reference take them: frame / fps in float.
  std::vector<float> seconds;
  for (const int frame : clip.frames) seconds.push_back(static_cast<float>(frame) / clip.fps);
  const int times = buffer.add(seconds, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR);
  buffer.accessor(times).minValues = {seconds.front()};  // required of animation inputs (§3.11)
  buffer.accessor(times).maxValues = {seconds.back()};

  const auto& kinds = scene.characters.kinds;
  std::vector<int> meshes(kinds.size(), -1);
  for (const CharacterTrack& track : clip.tracks) {
    if (track.kind < 0 || static_cast<std::size_t>(track.kind) >= kinds.size())
      throw std::invalid_argument("crowd_glb: a track's kind is not the scene's");
    const auto kind = static_cast<std::size_t>(track.kind);
    if (meshes[kind] < 0) meshes[kind] = add_kind_mesh(model, buffer, kinds[kind]);
    add_character(model, buffer, kinds[kind].skeleton, track, clip, meshes[kind], times);
  }

  std::ostringstream stream;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true))
    throw std::runtime_error("crowd_glb: tinygltf could not serialise the model");
  const std::string bytes = stream.str();
  return std::vector<unsigned char>(bytes.begin(), bytes.end());
}

}  // namespace crowd::assets
