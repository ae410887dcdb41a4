#include "rig/humanoid_names.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace untangle::rig {

namespace {

bool is_separator(char c) { return c == '_' || c == '.' || c == '-' || c == ' '; }
bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }
bool ends_with(const std::string& s, const std::string& p) {
  return s.size() >= p.size() && s.compare(s.size() - p.size(), p.size(), p) == 0;
}
bool contains(const std::string& s, const char* p) { return s.find(p) != std::string::npos; }

// Exporter prefixes, tried repeatedly in this order. The bool marks prefixes of helper bones
// (Rigify's mechanism bones, VRoid's adjustment and secondary-motion bones).
struct Prefix {
  const char* text;
  bool helper;
};
const Prefix kPrefixes[] = {
    {"armature_", false}, {"armature.", false}, {"def-", false},   {"org-", false},     {"mch-", true},
    {"j_bip_", false},    {"j_adj_", true},     {"j_sec_", true},  {"cc_base_", false}, {"bip001 ", false},
    {"bip001_", false},   {"bip01 ", false},    {"bip01_", false},
};

// Words inside a name that make it a helper, whatever body part it also names.
const char* const kHelperWords[] = {"end",    "nub",    "top",  "twist",   "roll",   "pole", "target",
                                    "helper", "socket", "ctrl", "control", "weapon", "prop"};
const char* const kFingerWords[] = {"thumb",  "index",  "middle", "ring", "pinky",
                                    "pinkie", "little", "finger", "palm", "digit"};

struct Word {
  const char* core;
  BodyPart part;
};
// Whole cores (after prefix, side and digits are gone). Words whose meaning depends on the rest of
// the skeleton ("shoulder", "hip", "foot", "hand") get their first reading here.
const Word kWords[] = {
    {"hips", BodyPart::kPelvis},     {"hip", BodyPart::kPelvis},          {"pelvis", BodyPart::kPelvis},
    {"spine", BodyPart::kSpine},     {"chest", BodyPart::kSpine},         {"upperchest", BodyPart::kSpine},
    {"torso", BodyPart::kSpine},     {"abdomen", BodyPart::kSpine},       {"waist", BodyPart::kSpine},
    {"neck", BodyPart::kNeck},       {"head", BodyPart::kHead},           {"clavicle", BodyPart::kClavicle},
    {"collar", BodyPart::kClavicle}, {"collarbone", BodyPart::kClavicle}, {"shoulder", BodyPart::kClavicle},
    {"arm", BodyPart::kUpperArm},    {"upperarm", BodyPart::kUpperArm},   {"uparm", BodyPart::kUpperArm},
    {"forearm", BodyPart::kForearm}, {"lowerarm", BodyPart::kForearm},    {"loarm", BodyPart::kForearm},
    {"elbow", BodyPart::kForearm},   {"hand", BodyPart::kHand},           {"wrist", BodyPart::kHand},
    {"upleg", BodyPart::kThigh},     {"thigh", BodyPart::kThigh},         {"upperleg", BodyPart::kThigh},
    {"leg", BodyPart::kShin},        {"shin", BodyPart::kShin},           {"calf", BodyPart::kShin},
    {"lowerleg", BodyPart::kShin},   {"loleg", BodyPart::kShin},          {"knee", BodyPart::kShin},
    {"foot", BodyPart::kFoot},       {"ankle", BodyPart::kFoot},          {"toe", BodyPart::kToe},
    {"toes", BodyPart::kToe},        {"toebase", BodyPart::kToe},         {"ball", BodyPart::kToe},
};

// Strips a trailing run of digits and separators ("spine.001" -> "spine"); true when digits went.
bool strip_trailing_number(std::string& s) {
  size_t end = s.size();
  while (end > 0 && (std::isdigit(static_cast<unsigned char>(s[end - 1])) || is_separator(s[end - 1]))) --end;
  const bool digits =
      std::any_of(s.begin() + end, s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
  s.resize(end);
  return digits;
}

// A side written at the end: ".L", "_r", "-L", " l", "_left".
Side strip_side_suffix(std::string& s) {
  for (const auto& [word, side] : {std::pair<const char*, Side>{"left", Side::kLeft}, {"right", Side::kRight}}) {
    if (ends_with(s, word) && s.size() > std::strlen(word) && is_separator(s[s.size() - std::strlen(word) - 1])) {
      s.resize(s.size() - std::strlen(word) - 1);
      return side;
    }
  }
  if (s.size() >= 3 && is_separator(s[s.size() - 2]) && (s.back() == 'l' || s.back() == 'r')) {
    const Side side = s.back() == 'l' ? Side::kLeft : Side::kRight;
    s.resize(s.size() - 2);
    return side;
  }
  return Side::kCenter;
}

// A side written at the start: "Left", "right_", "L_", "r " (and VRoid's "C_" for the centre).
Side strip_side_prefix(std::string& s) {
  Side side = Side::kCenter;
  size_t cut = 0;
  const bool letter_then_separator = s.size() > 2 && is_separator(s[1]);
  if (starts_with(s, "left")) {
    side = Side::kLeft;
    cut = 4;
  } else if (starts_with(s, "right")) {
    side = Side::kRight;
    cut = 5;
  } else if (letter_then_separator && (s[0] == 'l' || s[0] == 'r')) {
    side = s[0] == 'l' ? Side::kLeft : Side::kRight;
    cut = 2;
  } else if (letter_then_separator && s[0] == 'c') {
    cut = 2;
  }
  while (cut < s.size() && is_separator(s[cut])) ++cut;
  s.erase(0, cut);
  return side;
}

}  // namespace

NameClue read_joint_name(const std::string& name) {
  NameClue clue;
  std::string s = name;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (const size_t colon = s.find_last_of(":|"); colon != std::string::npos) s.erase(0, colon + 1);
  if (starts_with(s, "mixamorig")) {  // "mixamorig_", "mixamorig1_" once the colon became an underscore
    size_t cut = 9;
    while (cut < s.size() && (std::isdigit(static_cast<unsigned char>(s[cut])) || is_separator(s[cut]))) ++cut;
    s.erase(0, cut);
  }
  for (bool stripped = true; stripped;) {
    stripped = false;
    for (const Prefix& p : kPrefixes) {
      if (!starts_with(s, p.text)) continue;
      s.erase(0, std::strlen(p.text));
      clue.helper = clue.helper || p.helper;
      stripped = true;
    }
  }
  clue.side = strip_side_prefix(s);
  // Digits after a side ("upper_arm.L.001") continue the bone before them: a helper segment.
  const bool trailing = strip_trailing_number(s);
  if (clue.side == Side::kCenter) {
    clue.side = strip_side_suffix(s);
    if (clue.side != Side::kCenter && trailing) clue.helper = true;
  }
  strip_trailing_number(s);
  for (char c : s)
    if (std::isalpha(static_cast<unsigned char>(c))) clue.core += c;
  if (starts_with(clue.core, "ik")) clue.helper = true;
  for (const char* w : kHelperWords) clue.helper = clue.helper || contains(clue.core, w);
  if (clue.helper) return clue;
  for (const char* w : kFingerWords)
    if (contains(clue.core, w)) clue.part = BodyPart::kFinger;
  for (const Word& w : kWords)
    if (clue.part == BodyPart::kOther && clue.core == w.core) clue.part = w.part;
  return clue;
}

std::vector<NameClue> read_joint_names(const std::vector<std::string>& names) {
  std::vector<NameClue> clues;
  for (const std::string& n : names) clues.push_back(read_joint_name(n));
  auto side_has = [&](Side side, std::initializer_list<const char*> cores) {
    for (const NameClue& c : clues)
      for (const char* core : cores)
        if (c.side == side && !c.helper && c.core == core) return true;
    return false;
  };
  for (NameClue& c : clues) {
    if (c.helper) continue;
    const bool sided = c.side != Side::kCenter;
    if (c.core == "shoulder" && side_has(c.side, {"collar", "clavicle", "collarbone"})) c.part = BodyPart::kUpperArm;
    if (c.core == "hip" && sided) c.part = BodyPart::kThigh;
    if (c.core == "foot" && side_has(c.side, {"ankle"})) c.part = BodyPart::kToe;
    if (c.core == "hand" && side_has(c.side, {"wrist"})) c.part = BodyPart::kFinger;
  }
  return clues;
}

std::string naming_scheme(const std::vector<std::string>& names, const std::vector<NameClue>& clues) {
  std::string thigh, shin;
  bool dotted_side = false;
  for (size_t j = 0; j < clues.size(); ++j) {
    if (clues[j].side == Side::kCenter) continue;
    if (clues[j].part == BodyPart::kThigh && thigh.empty()) thigh = clues[j].core;
    if (clues[j].part == BodyPart::kShin && shin.empty()) shin = clues[j].core;
    dotted_side = dotted_side || ends_with(names[j], ".L") || ends_with(names[j], ".R") || ends_with(names[j], ".l") ||
                  ends_with(names[j], ".r");
  }
  bool mixamo = false, vroid = false, blender = false;
  for (const std::string& n : names) {
    std::string lower = n;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    mixamo = mixamo || contains(lower, "mixamorig");
    vroid = vroid || contains(lower, "j_bip_");
    blender = blender || starts_with(lower, "def-") || starts_with(lower, "org-");
  }
  if (mixamo || thigh == "upleg") return "mixamo";
  if (vroid || (thigh == "upperleg" && shin == "lowerleg")) return "vrm";
  if (blender || (thigh == "thigh" && shin == "shin" && dotted_side)) return "rigify";
  if (thigh == "thigh" && shin == "calf") return "unreal";
  return "plain";
}

}  // namespace untangle::rig
