#include "io/buffer_pack.h"

#include <algorithm>
#include <cstring>
#include <limits>

#include "io/accessor.h"
#include "io/document.h"

namespace untangle::io {

namespace {

void pad_to_4(std::vector<unsigned char>& data) {
  while (data.size() % 4 != 0) data.push_back(0);
}

std::string sniff_image_mime(const std::vector<unsigned char>& b) {
  if (b.size() >= 4 && b[0] == 0x89 && b[1] == 'P' && b[2] == 'N' && b[3] == 'G') return "image/png";
  if (b.size() >= 2 && b[0] == 0xFF && b[1] == 0xD8) return "image/jpeg";
  return "application/octet-stream";
}

bool in_range(int index, size_t size) { return index >= 0 && static_cast<size_t>(index) < size; }

}  // namespace

Status pack_buffers(tinygltf::Model& m, const std::string& path, size_t room) {
  // One allocation of the final size: the buffer holds the whole mesh, and every regrowth would
  // copy it again into fresh pages.
  size_t packed = room;
  for (const tinygltf::BufferView& view : m.bufferViews) packed += view.byteLength + 3;
  for (const tinygltf::Image& img : m.images) packed += img.image.size() + 3;
  std::vector<unsigned char> data;
  data.reserve(packed);
  for (size_t v = 0; v < m.bufferViews.size(); ++v) {
    tinygltf::BufferView& view = m.bufferViews[v];
    if (!in_range(view.buffer, m.buffers.size()))
      return file_error(path, "buffer view " + std::to_string(v) + " refers to a buffer that does not exist");
    const std::vector<unsigned char>& src = m.buffers[view.buffer].data;
    if (view.byteOffset > src.size() || view.byteLength > src.size() - view.byteOffset)
      return file_error(path, "buffer view " + std::to_string(v) + " reaches past the end of buffer " +
                                  std::to_string(view.buffer));
    pad_to_4(data);
    const size_t at = data.size();
    data.insert(data.end(), src.begin() + view.byteOffset, src.begin() + view.byteOffset + view.byteLength);
    view.buffer = 0;
    view.byteOffset = at;
  }
  if (data.size() > std::numeric_limits<uint32_t>::max() - 64u)
    return file_error(path, "the packed buffer would exceed the 4 GB glb limit");
  tinygltf::Buffer merged;
  if (!m.buffers.empty()) merged.name = m.buffers[0].name;
  merged.data = std::move(data);
  m.buffers.clear();
  if (!merged.data.empty() || !m.bufferViews.empty()) m.buffers.push_back(std::move(merged));
  for (tinygltf::Image& img : m.images) {
    if (img.bufferView >= 0 || !img.uri.empty() || img.image.empty()) continue;
    if (img.mimeType.empty()) img.mimeType = sniff_image_mime(img.image);
    img.bufferView = append_view(m, img.image.data(), img.image.size());
    img.image.clear();
    img.as_is = false;
  }
  return Status::ok();
}

int append_view(tinygltf::Model& m, const void* data, size_t size) {
  if (m.buffers.empty()) m.buffers.emplace_back();
  std::vector<unsigned char>& buffer = m.buffers[0].data;
  pad_to_4(buffer);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = size;
  view.target = 0;  // animation and bind-matrix data are no vertex attributes: the validator wants no target
  const auto* bytes = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), bytes, bytes + size);
  m.bufferViews.push_back(view);
  return static_cast<int>(m.bufferViews.size()) - 1;
}

int append_float_accessor(tinygltf::Model& m, int view, int type, size_t count, std::vector<double> min,
                          std::vector<double> max) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.byteOffset = 0;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = count;
  a.minValues = std::move(min);
  a.maxValues = std::move(max);
  m.accessors.push_back(a);
  return static_cast<int>(m.accessors.size()) - 1;
}

Status fill_position_bounds(tinygltf::Model& m, const std::string& path) {
  std::vector<int> ids;
  for (const tinygltf::Mesh& mesh : m.meshes)
    for (const tinygltf::Primitive& p : mesh.primitives) {
      if (auto it = p.attributes.find("POSITION"); it != p.attributes.end()) ids.push_back(it->second);
      for (const auto& target : p.targets)
        if (auto it = target.find("POSITION"); it != target.end()) ids.push_back(it->second);
    }
  for (const int id : ids) {
    if (!in_range(id, m.accessors.size())) return file_error(path, "a POSITION accessor does not exist");
    tinygltf::Accessor& a = m.accessors[id];
    if (a.minValues.size() == 3 && a.maxValues.size() == 3) continue;
    auto data = read_accessor(m, id, {{TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false}, path, "POSITION");
    if (!data.is_ok()) return data.status();
    if (data->count == 0) continue;
    std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
    for (size_t i = 0; i < data->count; ++i)
      for (int c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], data->values[3 * i + c]);
        hi[c] = std::max(hi[c], data->values[3 * i + c]);
      }
    a.minValues = lo;  // the values came from floats, so they match the data exactly
    a.maxValues = hi;
  }
  return Status::ok();
}

void clear_bind_matrix_targets(tinygltf::Model& m) {
  for (const tinygltf::Skin& s : m.skins) {
    if (!in_range(s.inverseBindMatrices, m.accessors.size())) continue;
    const int view = m.accessors[s.inverseBindMatrices].bufferView;
    if (in_range(view, m.bufferViews.size())) m.bufferViews[view].target = 0;
  }
}

}  // namespace untangle::io
