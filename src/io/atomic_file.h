#pragma once
// Atomic file replacement: a reader (or a crash) sees either the old file or the whole new one,
// never half of it, and a failed write leaves an existing file untouched.
#include <string>

#include "core/status.h"

namespace untangle::io {

// Writes `bytes` to a temporary file in the target's directory (so the rename stays on one file
// system), flushes it to disk, then renames it over `path`. On any failure the temporary file is
// removed and io_error names `path` and the reason.
Status write_file_atomically(const std::string& path, const std::string& bytes);

}  // namespace untangle::io
