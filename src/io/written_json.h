#pragma once
// PRIVATE to the io module. Repairs of what tinygltf serialises, made on the bytes it wrote.
#include <string>

#include "core/status.h"

namespace untangle::io {

// tinygltf writes an object that has no member to write (an empty node, scene or texture, as
// glTF allows them) as null, which no reader takes: every null element of a top-level array of
// the JSON becomes {} again, so indices stay as they were. `bytes` is a .glb (binary) or the JSON
// text of a .gltf; unchanged when there is nothing to repair.
Status restore_empty_objects(std::string& bytes, bool binary, bool pretty, const std::string& out);

}  // namespace untangle::io
