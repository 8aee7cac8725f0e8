#include "assets/gltf_accessors.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "retarget/scene/input_error.h"

namespace crowd::assets {
namespace {

using retarget::InputError;

[[noreturn]] void fail(const AccessorUse& use, int accessor, const std::string& message) {
  throw InputError(use.source + ": " + use.what + " (accessor " + std::to_string(accessor) + "): " + message);
}

std::string type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "type " + std::to_string(type);
  }
}

std::string component_name(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "component type " + std::to_string(component_type);
  }
}

template <typename T>
double load(const unsigned char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof value);
  return static_cast<double>(value);
}

// One component as a double, which holds every glTF component type exactly.
double component_at(const unsigned char* bytes, int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return load<std::int8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return load<std::uint8_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return load<std::int16_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<std::uint16_t>(bytes);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<std::uint32_t>(bytes);
    default: return load<float>(bytes);
  }
}

int component_size(const AccessorUse& use, int accessor, int component_type) {
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(component_type));
  if (size <= 0 || component_type == TINYGLTF_COMPONENT_TYPE_DOUBLE) fail(use, accessor, "unknown " + component_name(component_type));
  return size;
}

// `count` elements of `components` components each, from `byte_offset` bytes into buffer view
// `view`: strided by the view's byte stride (an accessor's elements) or packed (sparse blocks).
struct Block {
  int view = -1;
  std::size_t byte_offset = 0;
  std::size_t count = 0;
  int components = 1;
  int component_type = TINYGLTF_COMPONENT_TYPE_FLOAT;
  bool strided = true;
  std::string name;  // "", " (sparse indices)", " (sparse values)": for messages
};

// Where a block's elements lie, once checked to fit its view and the view its buffer.
struct BlockBytes {
  const unsigned char* first = nullptr;
  std::size_t stride = 0;
  int component_size = 4;
};

BlockBytes locate(const tinygltf::Model& model, const Block& block, const AccessorUse& use, int accessor) {
  const std::string what = "buffer view " + std::to_string(block.view) + block.name;
  if (block.view < 0 || static_cast<std::size_t>(block.view) >= model.bufferViews.size())
    fail(use, accessor, what + " does not exist");
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(block.view)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    fail(use, accessor, what + ": buffer " + std::to_string(view.buffer) + " does not exist");
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    fail(use, accessor, what + " (" + std::to_string(view.byteLength) + " bytes from byte " +
                            std::to_string(view.byteOffset) + ") does not fit its buffer of " +
                            std::to_string(data.size()) + " bytes");
  const int size = component_size(use, accessor, block.component_type);
  const std::size_t element = static_cast<std::size_t>(block.components * size);
  const std::size_t stride = block.strided && view.byteStride != 0 ? view.byteStride : element;
  if (stride < element)
    fail(use, accessor, what + ": byte stride " + std::to_string(stride) + " is shorter than an element (" +
                            std::to_string(element) + " bytes)");
  if (block.count > 0 && (block.byte_offset > view.byteLength || element > view.byteLength - block.byte_offset ||
                          block.count - 1 > (view.byteLength - block.byte_offset - element) / stride))
    fail(use, accessor, std::to_string(block.count) + " elements of " + std::to_string(element) + " bytes, " +
                            std::to_string(stride) + " apart, from byte " + std::to_string(block.byte_offset) +
                            " do not fit " + what + " (" + std::to_string(view.byteLength) + " bytes)");
  return {data.data() + view.byteOffset + block.byte_offset, stride, size};
}

std::vector<double> read_block(const tinygltf::Model& model, const Block& block, const AccessorUse& use, int accessor) {
  const BlockBytes bytes = locate(model, block, use, accessor);
  const auto components = static_cast<std::size_t>(block.components);
  std::vector<double> values(block.count * components);
  for (std::size_t i = 0; i < block.count; ++i)
    for (std::size_t c = 0; c < components; ++c)
      values[i * components + c] = component_at(
          bytes.first + i * bytes.stride + c * static_cast<std::size_t>(bytes.component_size), block.component_type);
  return values;
}

const tinygltf::Accessor& accessor_at(const tinygltf::Model& model, int index, const AccessorUse& use) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) fail(use, index, "does not exist");
  return model.accessors[static_cast<std::size_t>(index)];
}

// The accessor's components as doubles, sparse values substituted.
constexpr std::size_t kMaxElements = std::size_t{1} << 24;

std::vector<double> read_components(const tinygltf::Model& model, int index, const AccessorUse& use) {
  const tinygltf::Accessor& accessor = accessor_at(model, index, use);
  if (accessor.type != use.type)
    fail(use, index, "expected " + type_name(use.type) + " elements, got " + type_name(accessor.type));
  const int components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
  // A character's accessor holds at most a few hundred thousand elements; a count far past that is
  // a broken or hostile file, refused before anything is allocated for it.
  if (accessor.count > kMaxElements)
    fail(use, index, "expected at most " + std::to_string(kMaxElements) + " elements, got " + std::to_string(accessor.count));
  const Block block{accessor.bufferView, accessor.byteOffset, accessor.count, components, accessor.componentType, true, ""};
  // Without a buffer view the elements are zeros until sparse values replace some (the spec).
  std::vector<double> values = accessor.bufferView >= 0
                                   ? read_block(model, block, use, index)
                                   : std::vector<double>(accessor.count * static_cast<std::size_t>(components), 0.0);
  if (!accessor.sparse.isSparse) return values;

  const auto& sparse = accessor.sparse;
  if (sparse.count < 0 || static_cast<std::size_t>(sparse.count) > accessor.count)
    fail(use, index, "sparse count " + std::to_string(sparse.count) + " is not in [0, " + std::to_string(accessor.count) + "]");
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0) fail(use, index, "negative sparse byte offset");
  const int index_type = sparse.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(use, index, "sparse indices: expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, got " + component_name(index_type));
  const auto count = static_cast<std::size_t>(sparse.count);
  const std::vector<double> targets = read_block(
      model, {sparse.indices.bufferView, static_cast<std::size_t>(sparse.indices.byteOffset), count, 1, index_type, false,
              " (sparse indices)"},
      use, index);
  const std::vector<double> replacements = read_block(
      model, {sparse.values.bufferView, static_cast<std::size_t>(sparse.values.byteOffset), count, components,
              accessor.componentType, false, " (sparse values)"},
      use, index);
  for (std::size_t k = 0; k < count; ++k) {
    const double target = targets[k];
    if (target >= static_cast<double>(accessor.count))
      fail(use, index, "sparse index " + std::to_string(static_cast<std::uint64_t>(target)) + " is past the " +
                           std::to_string(accessor.count) + " elements");
    std::copy_n(replacements.begin() + static_cast<std::ptrdiff_t>(k * static_cast<std::size_t>(components)), components,
                values.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(target) * static_cast<std::size_t>(components)));
  }
  return values;
}

}  // namespace

std::size_t accessor_count(const tinygltf::Model& model, int accessor, const AccessorUse& use) {
  return accessor_at(model, accessor, use).count;
}

std::vector<float> read_float_accessor(const tinygltf::Model& model, int accessor, const AccessorUse& use,
                                       bool normalized_integers) {
  const int component_type = accessor_at(model, accessor, use).componentType;
  // glTF allows integer components for these attributes only as normalised values, so the
  // accessor's `normalized` flag, which some exporters leave out, is not required.
  double scale = 1.0;
  double lowest = -1.0;
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: lowest = -std::numeric_limits<double>::infinity(); break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: scale = 255.0; break;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: scale = 65535.0; break;
    case TINYGLTF_COMPONENT_TYPE_BYTE: scale = 127.0; break;
    case TINYGLTF_COMPONENT_TYPE_SHORT: scale = 32767.0; break;
    default: scale = 0.0;
  }
  if (scale == 0.0 || (!normalized_integers && component_type != TINYGLTF_COMPONENT_TYPE_FLOAT))
    fail(use, accessor,
         std::string("expected FLOAT") + (normalized_integers ? " or normalised (UNSIGNED_)BYTE or (UNSIGNED_)SHORT" : "") +
             " components, got " + component_name(component_type));
  const std::vector<double> components = read_components(model, accessor, use);
  std::vector<float> values(components.size());
  std::transform(components.begin(), components.end(), values.begin(),
                 [&](double c) { return static_cast<float>(std::max(c / scale, lowest)); });
  return values;
}

std::vector<std::uint32_t> read_unsigned_accessor(const tinygltf::Model& model, int accessor, const AccessorUse& use) {
  const int component_type = accessor_at(model, accessor, use).componentType;
  if (component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      component_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    fail(use, accessor, "expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT components, got " + component_name(component_type));
  const std::vector<double> components = read_components(model, accessor, use);
  std::vector<std::uint32_t> values(components.size());
  std::transform(components.begin(), components.end(), values.begin(),
                 [](double c) { return static_cast<std::uint32_t>(c); });
  return values;
}

}  // namespace crowd::assets
