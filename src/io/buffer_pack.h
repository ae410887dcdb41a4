#pragma once
// PRIVATE to the io module. Buffer surgery on a copy of the document before it is written: gather
// every buffer view into one buffer (indices unchanged, so every accessor, the file's animations'
// included, keeps its data), append new data, and make the accessors the validator checks carry
// what it wants.
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "core/status.h"

namespace untangle::io {

// Gathers every buffer view into one buffer without uri (each view 4-byte aligned, offsets fixed),
// so that a .glb holds a single BIN chunk and a .gltf a single embedded buffer. Images that came
// from data URIs become buffer views. Views out of their buffer's range are refused. `room`: bytes
// the caller will append (append_view), reserved with the packed ones so that appending moves
// nothing.
Status pack_buffers(tinygltf::Model& model, const std::string& path, size_t room = 0);

// Appends bytes to buffer 0 (created if missing) as a new buffer view without target; its index.
int append_view(tinygltf::Model& model, const void* data, size_t size);

// A float accessor on a whole view; min/max as given (empty for none). Its index.
int append_float_accessor(tinygltf::Model& model, int view, int type, size_t count, std::vector<double> min,
                          std::vector<double> max);

// POSITION accessors (primitives and morph targets) without min/max get them from their data.
Status fill_position_bounds(tinygltf::Model& model, const std::string& path);

// Inverse-bind-matrix views must not carry a vertex/index target.
void clear_bind_matrix_targets(tinygltf::Model& model);

}  // namespace untangle::io
