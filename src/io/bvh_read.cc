// The BVH reader: the hierarchy token by token (with the line of each token, for messages), then
// the motion line by line (one frame a line, as every writer puts it).
#include "io/bvh_read.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace untangle::io {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Token {
  std::string text;
  int line = 0;
};

class Cursor {
 public:
  Cursor(const std::string& text, const std::string& path) : text_(text), path_(path) {}

  // The next token of the current or a following line; empty at the end of the text.
  Token next() {
    skip_blanks(/*cross_lines=*/true);
    Token t;
    t.line = line_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) t.text += text_[at_++];
    return t;
  }
  // The rest of the current line, trimmed (a joint's name may hold spaces).
  std::string rest_of_line() {
    skip_blanks(/*cross_lines=*/false);
    std::string s;
    while (at_ < text_.size() && text_[at_] != '\n' && text_[at_] != '\r') s += text_[at_++];
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
    return s;
  }
  // The next non-blank line (the motion's rows); false at the end.
  bool next_line(std::string& out, int& line) {
    skip_blanks(/*cross_lines=*/true);
    if (at_ >= text_.size()) return false;
    line = line_;
    out = rest_of_line();
    return true;
  }
  int line() const { return line_; }
  Status error(int line, const std::string& what) const {
    return invalid_input(path_ + ":" + std::to_string(line) + ": " + what);
  }

 private:
  void skip_blanks(bool cross_lines) {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) {
      if (text_[at_] == '\n') {
        if (!cross_lines) return;
        ++line_;
      }
      ++at_;
    }
  }
  const std::string& text_;
  const std::string& path_;
  size_t at_ = 0;
  int line_ = 1;
};

// A finite decimal number and nothing else ("nan", "inf" and "1.5x" are not).
bool parse_number(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char c = text[0];
  if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.')) return false;
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(out);
}

bool parse_channel(const std::string& word, BvhChannel& out) {
  static const char* const kNames[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i)
    if (word == kNames[i]) {
      out = static_cast<BvhChannel>(i);
      return true;
    }
  return false;
}

Status read_vector(Cursor& in, const std::string& what, Vec3& out) {
  for (int a = 0; a < 3; ++a) {
    const Token t = in.next();
    if (!parse_number(t.text, out[a]))
      return in.error(t.line, what + " needs three numbers, found '" + t.text + "'");
  }
  return Status::ok();
}

// CHANNELS n c1 ... cn: 6 at the root (3 positions, 3 rotations), 3 rotations or 6 elsewhere;
// each axis at most once.
Status read_channels(Cursor& in, BvhJoint& joint, bool root) {
  const Token count = in.next();
  double n = 0;
  if (!parse_number(count.text, n) || (n != 3 && n != 6))
    return in.error(count.line, "joint '" + joint.name + "' has CHANNELS '" + count.text + "' (3 or 6 are read)");
  if (root && n != 6) return in.error(count.line, "the root '" + joint.name + "' needs 6 channels (3 positions, 3 rotations)");
  bool seen[6] = {false, false, false, false, false, false};
  int rotations = 0;
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const Token t = in.next();
    BvhChannel c;
    if (!parse_channel(t.text, c)) return in.error(t.line, "joint '" + joint.name + "' has an unknown channel '" + t.text + "'");
    if (seen[static_cast<int>(c)]) return in.error(t.line, "joint '" + joint.name + "' lists channel '" + t.text + "' twice");
    seen[static_cast<int>(c)] = true;
    rotations += c >= BvhChannel::kXrotation ? 1 : 0;
    joint.channels.push_back(c);
  }
  if (rotations != 3) return in.error(count.line, "joint '" + joint.name + "' needs the three rotation channels");
  return Status::ok();
}

// "End Site { OFFSET x y z }" below the innermost open joint.
Status read_end_site(Cursor& in, const Token& end, const std::vector<int>& open, BvhTake& take) {
  const Token site = in.next();
  if (site.text != "Site") return in.error(site.line, "'End' must be followed by 'Site'");
  if (open.empty()) return in.error(end.line, "an End Site outside a joint");
  if (Token b = in.next(); b.text != "{") return in.error(b.line, "expected '{' after End Site");
  if (Token o = in.next(); o.text != "OFFSET") return in.error(o.line, "an End Site needs an OFFSET");
  BvhJoint& owner = take.joints[open.back()];
  if (Status s = read_vector(in, "OFFSET", owner.end_offset); !s.is_ok()) return s;
  owner.has_end = true;
  if (Token b = in.next(); b.text != "}") return in.error(b.line, "expected '}' to close the End Site");
  return Status::ok();
}

// "ROOT name" or "JOINT name", then "{ OFFSET x y z CHANNELS n ...": the joint is appended and
// stays open (its children and '}' follow).
Status read_joint_header(Cursor& in, const Token& keyword, int parent, BvhTake& take) {
  if (static_cast<int>(take.joints.size()) >= kMaxBvhJoints)
    return in.error(keyword.line, "more than " + std::to_string(kMaxBvhJoints) + " joints");
  BvhJoint joint;
  const int name_line = in.line();
  joint.name = in.rest_of_line();
  if (joint.name.empty()) return in.error(name_line, keyword.text + " needs a name");
  joint.parent = parent;
  if (Token b = in.next(); b.text != "{") return in.error(b.line, "expected '{' after " + keyword.text + " " + joint.name);
  if (Token o = in.next(); o.text != "OFFSET") return in.error(o.line, "joint '" + joint.name + "' needs an OFFSET first");
  if (Status s = read_vector(in, "OFFSET", joint.offset); !s.is_ok()) return s;
  if (Token c = in.next(); c.text != "CHANNELS")
    return in.error(c.line, "joint '" + joint.name + "' needs CHANNELS after its OFFSET");
  if (Status s = read_channels(in, joint, parent < 0); !s.is_ok()) return s;
  joint.first_value = take.values_per_frame;
  take.values_per_frame += static_cast<int>(joint.channels.size());
  take.joints.push_back(std::move(joint));
  return Status::ok();
}

// HIERARCHY ROOT ... up to and including MOTION, with an explicit stack of the joints whose '}'
// is still to come (no recursion: a thousand nested joints must not exhaust the stack).
Status read_hierarchy(Cursor& in, BvhTake& take) {
  Token t = in.next();
  if (t.text != "HIERARCHY") return in.error(t.line, "a BVH file starts with HIERARCHY, not '" + t.text + "'");
  t = in.next();
  if (t.text != "ROOT") return in.error(t.line, "the hierarchy starts with ROOT, not '" + t.text + "'");
  std::vector<int> open;
  for (;;) {
    if (t.text == "End") {
      if (Status s = read_end_site(in, t, open, take); !s.is_ok()) return s;
    } else {
      if (Status s = read_joint_header(in, t, open.empty() ? -1 : open.back(), take); !s.is_ok()) return s;
      open.push_back(static_cast<int>(take.joints.size()) - 1);
    }
    // Close what ends here, then read the next node (or the end of the hierarchy).
    for (t = in.next(); t.text == "}"; t = in.next()) {
      open.pop_back();
      if (open.empty()) break;
    }
    if (open.empty()) {
      if (t.text == "}") t = in.next();
      if (t.text == "ROOT") return in.error(t.line, "a second ROOT (one skeleton per take is read)");
      if (t.text != "MOTION") return in.error(t.line, "expected MOTION after the hierarchy, found '" + t.text + "'");
      return Status::ok();
    }
    if (t.text.empty()) return in.error(t.line, "the file ends inside joint '" + take.joints[open.back()].name + "'");
    if (t.text != "JOINT" && t.text != "End")
      return in.error(t.line, "expected JOINT, End Site or '}' in joint '" + take.joints[open.back()].name +
                                  "', found '" + t.text + "'");
  }
}

// "Frames: N" and "Frame Time: T" (also "Frames:N").
Status read_motion_header(Cursor& in, BvhTake& take) {
  Token t = in.next();
  std::string count = t.text.size() > 7 && t.text.rfind("Frames:", 0) == 0 ? t.text.substr(7) : "";
  if (count.empty()) {
    if (t.text != "Frames:") return in.error(t.line, "expected 'Frames:' after MOTION, found '" + t.text + "'");
    count = in.next().text;
  }
  double frames = 0;
  if (!parse_number(count, frames) || frames < 1 || frames != std::floor(frames))
    return in.error(t.line, "Frames must be a whole number of at least 1, not '" + count + "'");
  if (frames * take.values_per_frame > static_cast<double>(kMaxBvhValues))
    return in.error(t.line, std::string("the take has ") + count + " frames of " + std::to_string(take.values_per_frame) +
                                " values, more than the " + std::to_string(kMaxBvhValues) + " values read");
  take.frame_count = static_cast<int>(frames);
  const Token f = in.next(), time = in.next();
  if (f.text != "Frame" || time.text != "Time:") return in.error(f.line, "expected 'Frame Time:' after Frames");
  const Token value = in.next();
  if (!parse_number(value.text, take.frame_time) || take.frame_time < kMinBvhFrameTime || take.frame_time > kMaxBvhFrameTime)
    return in.error(value.line, "Frame Time must be seconds between 0.0001 and 10, not '" + value.text + "'");
  return Status::ok();
}

Status read_rows(Cursor& in, BvhTake& take) {
  take.values.resize(static_cast<size_t>(take.frame_count) * take.values_per_frame);
  std::string row;
  int line = 0;
  for (int f = 0; f < take.frame_count; ++f) {
    if (!in.next_line(row, line))
      return in.error(in.line(), "the file ends after " + std::to_string(f) + " of " + std::to_string(take.frame_count) + " frames");
    std::istringstream words(row);
    std::string word;
    int n = 0;
    while (words >> word) {
      double v = 0;
      if (!parse_number(word, v)) return in.error(line, "frame " + std::to_string(f) + " has a value '" + word + "' that is not a number");
      if (n < take.values_per_frame) take.values[static_cast<size_t>(f) * take.values_per_frame + n] = v;
      ++n;
    }
    if (n != take.values_per_frame)
      return in.error(line, "frame " + std::to_string(f) + " has " + std::to_string(n) + " values, the hierarchy has " +
                                std::to_string(take.values_per_frame) + " channels");
  }
  if (in.next_line(row, line))
    return in.error(line, "more rows than the " + std::to_string(take.frame_count) + " frames the header states");
  return Status::ok();
}

Mat3 axis_rotation(BvhChannel c, double degrees) {
  const double a = degrees * kPi / 180.0;
  const Vec3 axis = c == BvhChannel::kXrotation ? Vec3::UnitX() : c == BvhChannel::kYrotation ? Vec3::UnitY() : Vec3::UnitZ();
  return Eigen::AngleAxisd(a, axis).toRotationMatrix();
}

}  // namespace

StatusOr<BvhTake> parse_bvh(const std::string& text, const std::string& path) {
  BvhTake take;
  take.path = path;
  Cursor in(text, path);
  if (Status s = read_hierarchy(in, take); !s.is_ok()) return s;
  if (Status s = read_motion_header(in, take); !s.is_ok()) return s;
  if (Status s = read_rows(in, take); !s.is_ok()) return s;
  return take;
}

StatusOr<BvhTake> read_bvh(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return Status(StatusCode::kNotFound, path + ": cannot open the file");
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  if (size < 0) return io_error(path + ": cannot read the file");
  if (size > kMaxBvhFileBytes)
    return invalid_input(path + ": the file is larger than the " + std::to_string(kMaxBvhFileBytes >> 20) + " MB Untangle reads");
  file.seekg(0);
  std::string text(static_cast<size_t>(size), '\0');
  if (!file.read(&text[0], size)) return io_error(path + ": cannot read the file");
  return parse_bvh(text, path);
}

Quat bvh_local_rotation(const BvhTake& take, int frame, int j) {
  const BvhJoint& joint = take.joints[j];
  Mat3 r = Mat3::Identity();
  for (size_t c = 0; c < joint.channels.size(); ++c)
    if (joint.channels[c] >= BvhChannel::kXrotation)
      r = r * axis_rotation(joint.channels[c], take.value(frame, joint.first_value + static_cast<int>(c)));
  return Quat(r).normalized();
}

Vec3 bvh_local_translation(const BvhTake& take, int frame, int j) {
  const BvhJoint& joint = take.joints[j];
  Vec3 t = joint.offset;
  for (size_t c = 0; c < joint.channels.size(); ++c)
    if (joint.channels[c] < BvhChannel::kXrotation)
      t[static_cast<int>(joint.channels[c])] += take.value(frame, joint.first_value + static_cast<int>(c));
  return t;
}

}  // namespace untangle::io
