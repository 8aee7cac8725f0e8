// Reading glTF 2.0 accessors (the spec's §3.6, "Binary data storage"): typed, strided views of a
// buffer, with sparse substitution, as flat arrays of components (element after element, each
// element's components in order; a MAT4 is 16 floats, column after column).
//
// Accepted: any byte stride the buffer view gives (0: tightly packed); an accessor without a
// buffer view (all zeros, as the spec says) or with sparse values replacing some elements. Byte
// order is little-endian, as glTF's is. Rejected (InputError "SOURCE: WHAT (accessor N): what
// was expected"): an index out of range, an element type other than the one asked for, a
// component type the use does not allow, an accessor, buffer view or sparse block that does not
// fit its buffer, a sparse index out of range.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace crowd::assets {

// Who reads an accessor and what it must be: messages name `what` (say "POSITION of mesh 0
// primitive 1") and `source` (the file).
struct AccessorUse {
  std::string source;
  std::string what;
  int type = TINYGLTF_TYPE_SCALAR;  // TINYGLTF_TYPE_*: the element type expected
};

// Float components: FLOAT as written; with `normalized_integers`, also normalised unsigned or
// signed bytes and shorts (glTF's encoding of weights, texture coordinates and colours), mapped
// to [0, 1] (c / 255, c / 65535) or [-1, 1] (max(c / 127, -1), max(c / 32767, -1)).
std::vector<float> read_float_accessor(const tinygltf::Model& model, int accessor, const AccessorUse& use,
                                       bool normalized_integers);

// Unsigned integer components (indices, joint indices): UNSIGNED_BYTE, UNSIGNED_SHORT or
// UNSIGNED_INT, not normalised.
std::vector<std::uint32_t> read_unsigned_accessor(const tinygltf::Model& model, int accessor, const AccessorUse& use);

// The element count of accessor `accessor` (InputError when it does not exist).
std::size_t accessor_count(const tinygltf::Model& model, int accessor, const AccessorUse& use);

}  // namespace crowd::assets
