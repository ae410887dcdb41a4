#pragma once
// Atomic file replacement: a reader (or a crash) sees either the old file or the whole new one,
// never half of it, and a failed write leaves an existing file untouched.
#include <string>

#include "core/status.h"

namespace untangle::io {

// How far a replacement goes before write_file_atomically returns.
//  kFlushed: the new bytes reach the disk (fsync) before the rename, so that even a power cut
//    just after leaves the old file or the whole new one. For what the user made and cannot make
//    again: the editor's saves and its autosave.
//  kRenamed: the rename alone. A crash or kill of the process still leaves the old file or the
//    whole new one; only a power cut within the kernel's writeback delay (seconds) may, on some
//    file systems, leave the new name empty. For what a command derives from its inputs and makes
//    again by running again: untangle-cli's outputs, as cp and exporters do. The flush was 3.8 ms
//    of the 4.7 ms a 206 KB motion took to write on the project's machine.
enum class Durability { kFlushed, kRenamed };

// Writes `bytes` to a temporary file in the target's directory (so the rename stays on one file
// system), flushes it to disk (kFlushed), then renames it over `path`. On any failure the temporary file is
// removed and io_error names `path` and the reason. SIGINT, SIGTERM or SIGHUP while it writes
// remove the temporary file too, then do what they did before (by default, end the process).
// Refused before writing: a missing folder, a target that is not a regular file (a device, a
// FIFO, a directory). A file-size limit makes the write fail (SIGXFSZ is ignored while writing),
// and temporaries that killed writers left beside the target are removed.
Status write_file_atomically(const std::string& path, const std::string& bytes,
                             Durability durability = Durability::kFlushed);

// The checks write_file_atomically makes before writing (the folder exists, the target is a
// regular file or absent), for callers that want to refuse before hours of work, not after.
Status check_output_path(const std::string& path);

// Test hook: every later write sleeps this long halfway through its bytes (0, the default: none),
// so that a test can signal a process while its temporary file exists.
void pause_mid_write_for_testing(int milliseconds);

}  // namespace untangle::io
