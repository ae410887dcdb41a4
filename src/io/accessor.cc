#include "io/accessor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "io/document.h"

namespace untangle::io {

int type_components(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

int component_bytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;  // DOUBLE is not glTF 2.0
  }
}

namespace {

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

const char* component_name(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "byte";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "unsigned byte";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "short";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "unsigned short";
    case TINYGLTF_COMPONENT_TYPE_INT: return "int";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "unsigned int";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "float";
    default: return "an unknown component type";
  }
}

// One component at p (little-endian, as glTF stores it), normalized if asked.
double read_component(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      uint8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// Buffer view `v`'s bytes, checked to lie inside its buffer; `label` names who reads it.
struct ViewBytes {
  const unsigned char* data = nullptr;
  uint64_t length = 0;
};
StatusOr<ViewBytes> view_bytes(const tinygltf::Model& model, int v, const std::string& label, const std::string& path) {
  if (v < 0 || v >= static_cast<int>(model.bufferViews.size()))
    return file_error(path, label + " refers to buffer view " + std::to_string(v) + ", which does not exist");
  const tinygltf::BufferView& view = model.bufferViews[v];
  const std::string view_label = "buffer view " + std::to_string(v);
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()))
    return file_error(path, label + ": " + view_label + " refers to a buffer that does not exist");
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset)
    return file_error(path, label + ": " + view_label + " reaches past the end of buffer " +
                                std::to_string(view.buffer) + " (" + std::to_string(view.byteOffset) + " + " +
                                std::to_string(view.byteLength) + " > " + std::to_string(data.size()) + " bytes)");
  return ViewBytes{data.data() + view.byteOffset, view.byteLength};
}

// A sparse accessor's substitutions (glTF 2.0, 3.6.2.3): `count` increasing indices below the
// accessor's count, and as many values of its type, each inside its view.
Status check_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a, int element_bytes,
                    const std::string& label, const std::string& path) {
  const auto& sparse = a.sparse;
  if (sparse.count < 1 || static_cast<size_t>(sparse.count) > a.count)
    return file_error(path, label + " is sparse with " + std::to_string(sparse.count) + " substitutions for " +
                                std::to_string(a.count) + " elements");
  const int index_type = sparse.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return file_error(path, label + ": its sparse indices are not unsigned integers");
  const int index_bytes = component_bytes(index_type);
  const uint64_t count = static_cast<uint64_t>(sparse.count);
  auto indices = view_bytes(model, sparse.indices.bufferView, label + " (sparse indices)", path);
  if (!indices.is_ok()) return indices.status();
  auto values = view_bytes(model, sparse.values.bufferView, label + " (sparse values)", path);
  if (!values.is_ok()) return values.status();
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    return file_error(path, label + ": its sparse indices or values start at a negative byte offset");
  const uint64_t index_offset = static_cast<uint64_t>(sparse.indices.byteOffset);
  const uint64_t value_offset = static_cast<uint64_t>(sparse.values.byteOffset);
  if (index_offset > indices->length || (indices->length - index_offset) / index_bytes < count ||
      value_offset > values->length || (values->length - value_offset) / element_bytes < count)
    return file_error(path, label + ": its sparse indices or values reach past the end of their buffer view");
  double last = -1.0;
  for (uint64_t i = 0; i < count; ++i) {
    const double at = read_component(indices->data + index_offset + i * index_bytes, index_type, false);
    if (at <= last || at >= static_cast<double>(a.count))
      return file_error(path, label + ": its sparse indices are not increasing below " + std::to_string(a.count));
    last = at;
  }
  return Status::ok();
}

}  // namespace

StatusOr<AccessorLayout> check_accessor(const tinygltf::Model& model, int index, const AccessorSpec& spec,
                                        const std::string& path, const std::string& what) {
  const std::string label = "accessor " + std::to_string(index) + " (" + what + ")";
  if (index < 0 || index >= static_cast<int>(model.accessors.size()))
    return file_error(path, label + " does not exist (the file has " + std::to_string(model.accessors.size()) +
                                " accessors)");
  const tinygltf::Accessor& a = model.accessors[index];
  if (a.sparse.isSparse && !spec.allow_sparse)
    return file_error(path, label + " is sparse, which Untangle does not read");
  AccessorLayout out;
  out.components = type_components(a.type);
  out.component_bytes = component_bytes(a.componentType);
  const int bytes = out.component_bytes;
  if (out.components == 0 || bytes == 0)
    return file_error(path, label + " has an invalid type or component type");
  if (!spec.types.accepts(a.type) || !spec.component_types.accepts(a.componentType))
    return file_error(path, label + " is " + type_name(a.type) + " of " + component_name(a.componentType) +
                                ", which is not allowed here");
  const bool is_float = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
  if (spec.require_normalized_integers && !is_float && !a.normalized)
    return file_error(path, label + " holds integers that are not marked normalized");
  // Matrix columns of 1- and 2-byte components are padded to 4 bytes; no glTF data Untangle reads uses them.
  if (out.components >= 4 && a.type != TINYGLTF_TYPE_VEC4 && bytes < 4)
    return file_error(path, label + " is a matrix of " + component_name(a.componentType) + ", which is not supported");
  const uint64_t element = static_cast<uint64_t>(out.components) * bytes;
  if (a.sparse.isSparse)
    if (Status s = check_sparse(model, a, static_cast<int>(element), label, path); !s.is_ok()) return s;
  if (a.bufferView < 0) {
    // The spec: an accessor without a buffer view is all zeros (only sparse data would change that).
    if (a.count > (uint64_t(1) << 28)) return file_error(path, label + " has an implausible count");
    return out;
  }
  auto view_data = view_bytes(model, a.bufferView, label, path);
  if (!view_data.is_ok()) return view_data.status();
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  const std::string view_label = "buffer view " + std::to_string(a.bufferView);
  out.stride = view.byteStride == 0 ? element : view.byteStride;
  if (out.stride < element || out.stride % bytes != 0)
    return file_error(path, label + ": byteStride " + std::to_string(view.byteStride) + " of " + view_label +
                                " does not fit its elements");
  if (a.count > 0) {
    // Division instead of multiplication: a hostile count must not overflow the check itself.
    const uint64_t length = view.byteLength;
    if (a.byteOffset > length || element > length - a.byteOffset ||
        (a.count - 1) > (length - a.byteOffset - element) / out.stride)
      return file_error(path, label + " reaches past the end of " + view_label + " (" + std::to_string(a.count) +
                                  " elements from byte " + std::to_string(a.byteOffset) + " in " +
                                  std::to_string(view.byteLength) + " bytes)");
  }
  out.data = view_data->data + a.byteOffset;
  return out;
}

double AccessorView::value(size_t element, int component) const {
  if (!layout_.data) return 0.0;  // no buffer view: zeros
  return read_component(layout_.data + element * layout_.stride + component * layout_.component_bytes, component_type_,
                        normalized_);
}

StatusOr<AccessorView> view_accessor(const tinygltf::Model& model, int index, const AccessorSpec& spec,
                                     const std::string& path, const std::string& what) {
  auto layout = check_accessor(model, index, spec, path, what);
  if (!layout.is_ok()) return layout.status();
  const tinygltf::Accessor& a = model.accessors[index];
  AccessorView view;
  view.layout_ = *layout;
  view.count_ = a.count;
  view.component_type_ = a.componentType;
  view.normalized_ = a.normalized;
  // Only floats can be NaN or infinite.
  if (layout->data && a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    for (size_t i = 0; i < a.count; ++i)
      for (int c = 0; c < layout->components; ++c)
        if (!std::isfinite(view.value(i, c)))
          return file_error(path, "accessor " + std::to_string(index) + " (" + what + ") holds NaN or infinity (element " +
                                      std::to_string(i) + ")");
  return view;
}

StatusOr<AccessorData> read_accessor(const tinygltf::Model& model, int index, const AccessorSpec& spec,
                                     const std::string& path, const std::string& what) {
  auto view = view_accessor(model, index, spec, path, what);
  if (!view.is_ok()) return view.status();
  AccessorData out;
  out.components = view->components();
  out.count = view->count();
  out.values.resize(out.count * out.components);
  for (size_t i = 0; i < out.count; ++i)
    for (int c = 0; c < out.components; ++c) out.values[i * out.components + c] = view->value(i, c);
  return out;
}

}  // namespace untangle::io
