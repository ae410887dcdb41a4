#pragma once
// PRIVATE to the io module. One cheap pass over JSON text before the real parser sees it: how
// deep arrays and objects nest (tinygltf turns extras and extensions into values recursively, so
// a file nested thousands of levels deep would overflow the stack), and what kind of value each
// member of the top-level object holds (tinygltf silently skips a member of the wrong type), and how
// many joints the largest skin lists (the joint limit, checked before the parser's costly pass).
// Malformed text is not judged here: the parser refuses it afterwards.
#include <cstddef>
#include <string>
#include <vector>

namespace untangle::io {

struct JsonTopMember {
  std::string key;   // as written between the quotes (escapes left as they are)
  char first = 0;    // the first character of its value: '{', '[', '"', a digit, '-', 't', 'f', 'n'
};

struct JsonScan {
  bool too_deep = false;      // nesting passed `max_depth`; the scan stopped there
  size_t too_deep_at = 0;     // byte offset of the bracket that passed it
  std::string too_deep_in;    // the top-level member it lies in ("" when none)
  std::vector<JsonTopMember> top_members;  // in the order written (all of them, when not too deep)
  // The longest "joints" array of the top-level "skins": glTF makes a skin's joints unique, so a
  // character has at least this many, known before the parser builds a node of the file.
  size_t largest_skin_joints = 0;
};

// Scans `size` bytes of `text`; brackets inside strings do not count. Nesting depth counts open
// arrays and objects: `{}` is 1, `{"a": [1]}` is 2.
JsonScan scan_json(const char* text, size_t size, int max_depth);

}  // namespace untangle::io
