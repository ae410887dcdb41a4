#pragma once
// The one entry of the load-path fuzz harness: bytes -> a file -> load_character (as `untangle-cli
// info` reads it, animations included) -> what `info` computes from it -> the pose match against
// the default character, both ways. The libFuzzer target (load_fuzzer.cc, fuzz preset) and the
// regression replay (regression_replay_test.cc, every build) run the same code, so a finding
// replays in the default build exactly as the fuzzer saw it.
#include <cstddef>
#include <cstdint>
#include <string>

namespace untangle::fuzz {

// What one input did. A crash, a hang or an out-of-bounds read is the sanitizers' to catch; the
// rules the sanitizers cannot see are checked here and break as `violation`.
struct LoadPathOutcome {
  bool loaded = false;    // load_character accepted the input
  bool matched = false;   // ... and it is the default character, whose pose was matched
  std::string refusal;    // the loader's message when it refused
  std::string violation;  // "" when every rule held; else the broken rule, as a sentence
};

// Writes `data` to a scratch folder (as input.gltf when it starts with '{', else input.glb) and
// runs the load path on it. The first call makes the scratch folder and loads the default character.
//
// The scratch folder is the input's whole world: beside the input lie a regular buffer, a
// subfolder, a FIFO (opening it would block: the fuzzer's -timeout catches that), a directory and a
// symbolic link out of the folder; one level up lies a canary file that no URI may read. The
// rules checked:
//  - the canary is never opened (a URI escaped the input's folder);
//  - a refusal is an input error whose message starts with the input's path;
//  - a loaded character has a root, a pose of 3 coordinates per joint, finite numbers in its pose,
//    its energy's clearance and its animations' keys, and times that never go back;
//  - a matched pose has the default character's size and finite numbers.
LoadPathOutcome run_load_path(const uint8_t* data, size_t size);

// The folder the input is written to (made on first use), for tests of the harness itself.
std::string scratch_folder();

// The names the scratch folder holds beside the input, for the dictionary (gltf.dict) and tests.
constexpr const char* kScratchBuffer = "buffer.bin";
constexpr const char* kScratchSubBuffer = "sub/buffer.bin";
constexpr const char* kScratchFifo = "fifo.bin";
constexpr const char* kScratchDirectory = "folder.bin";
constexpr const char* kScratchLinkOut = "link.bin";   // -> ../canary.bin
constexpr const char* kCanaryUri = "../canary.bin";  // as a URI from the input's folder

}  // namespace untangle::fuzz
