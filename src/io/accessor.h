#pragma once
// PRIVATE to the io module. Reading accessors with every byte checked against its buffer view and
// buffer, so that a broken file gives a message instead of a crash.
#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/status.h"

namespace untangle::io {

// A few glTF codes, of which an accessor's must be one; an empty list accepts anything. A literal
// type, so that the readers' specs are fixed at compile time: as std::vectors they were built by
// static constructors, whose code and heap pages every start-up of every command touched.
class CodeList {
 public:
  constexpr CodeList() = default;
  constexpr CodeList(std::initializer_list<int> codes) {
    for (int code : codes) {
      if (count_ == kCapacity) throw std::length_error("CodeList holds at most 6 codes");  // at compile time: an error
      codes_[count_++] = code;
    }
  }
  bool accepts(int code) const {
    if (count_ == 0) return true;
    for (int i = 0; i < count_; ++i)
      if (codes_[i] == code) return true;
    return false;
  }

 private:
  static constexpr int kCapacity = 6;  // glTF's rotation outputs allow five component types
  int codes_[kCapacity] = {};
  int count_ = 0;
};

// What a caller accepts.
struct AccessorSpec {
  CodeList types;            // TINYGLTF_TYPE_*
  CodeList component_types;  // TINYGLTF_COMPONENT_TYPE_*
  bool require_normalized_integers = false;  // integer data must be `normalized` (weights, rotations)
  // Sparse storage is checked and accepted only where Untangle carries the data over without
  // reading it (morph targets, which Blender writes sparse); a view of a sparse accessor does not
  // show its substitutions.
  bool allow_sparse = false;
};

// Where an accessor's elements lie, every byte of them checked to be inside its view and buffer.
struct AccessorLayout {
  int components = 0;
  int component_bytes = 0;
  uint64_t stride = 0;                 // bytes from one element to the next
  const unsigned char* data = nullptr;  // the first element; null for an accessor without a view (zeros)
};

struct AccessorData {
  int components = 0;          // per element (3 for VEC3, 16 for MAT4)
  size_t count = 0;            // elements
  std::vector<double> values;  // count * components; normalized integers mapped to [0,1] / [-1,1]
};

// The accessor's type, component type, view, stride and bounds checked against `spec`, without
// reading its values; messages as read_accessor's.
StatusOr<AccessorLayout> check_accessor(const tinygltf::Model& model, int index, const AccessorSpec& spec,
                                        const std::string& path, const std::string& what);

// An accessor checked as read_accessor checks it, whose values are read where they lie instead of
// copied out: the skin's accessors are most of a character file, and a reader that only checks
// them or keeps a little of each (a capsules-only load) would otherwise fill, and in a fresh
// process fault in, an array of doubles for each.
class AccessorView {
 public:
  int components() const { return layout_.components; }
  size_t count() const { return count_; }
  // read_accessor's values[element * components() + component].
  double value(size_t element, int component) const;

 private:
  friend StatusOr<AccessorView> view_accessor(const tinygltf::Model&, int, const AccessorSpec&, const std::string&,
                                              const std::string&);
  AccessorLayout layout_;
  size_t count_ = 0;
  int component_type_ = 0;
  bool normalized_ = false;
};

// `what` says what the accessor is for ("POSITION of mesh 'Body' primitive 0"); messages read
// "PATH: accessor 4 (WHAT): problem". Float data is checked for NaN and infinity. Sparse accessors
// are refused.
StatusOr<AccessorView> view_accessor(const tinygltf::Model& model, int index, const AccessorSpec& spec,
                                     const std::string& path, const std::string& what);
// The view's values copied out.
StatusOr<AccessorData> read_accessor(const tinygltf::Model& model, int index, const AccessorSpec& spec,
                                     const std::string& path, const std::string& what);

// Every accessor the document uses (mesh attributes, morph targets and indices, inverse bind
// matrices, animation samplers) checked against its use with check_accessor, and counts that must
// agree (attributes of one primitive, matrices per joint, values per key). Untangle reads only some
// of them, but writes all of them back: a broken one is refused here, naming the accessor, not
// carried over.
Status check_accessor_uses(const tinygltf::Model& model, const std::string& path);

// Number of components of a TINYGLTF_TYPE_* (0 when unknown) and bytes of a component type (0 when unknown).
int type_components(int type);
int component_bytes(int component_type);

}  // namespace untangle::io
