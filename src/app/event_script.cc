#include "app/event_script.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <utility>

#include "app/strict_number.h"
#include "ui/keys.h"

namespace untangle::app {
namespace {

// A drag or wait longer than this is a typo, not a script (ten minutes at 60 frames a second).
constexpr int kMaxEventFrames = 36000;
constexpr int kKeyFrames = 2;  // pressed in one frame, released in the next

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

bool parse_mods(const std::string& text, Mods* mods) {
  std::stringstream parts(lower(text));
  std::string part;
  bool any = false;
  while (std::getline(parts, part, '+')) {
    if (part == "ctrl" || part == "control") mods->ctrl = true;
    else if (part == "shift") mods->shift = true;
    else if (part == "alt") mods->alt = true;
    else if (part == "super" || part == "cmd") mods->super = true;
    else return false;
    any = true;
  }
  return any;
}

int button_index(const std::string& name) {
  const std::string n = lower(name);
  if (n == "left") return 0;
  if (n == "right") return 1;
  if (n == "middle") return 2;
  return -1;
}

// Parses one line's words into `event`; returns what is wrong with them ("" when nothing is).
std::string parse_words(const std::vector<std::string>& w, ScriptEvent* event) {
  const std::string verb = lower(w[0]);
  const std::size_t n = w.size();
  auto number = [&](std::size_t i, double* out) { return parse_double(w[i], out); };
  auto count = [&](std::size_t i, int* out) { return parse_int(w[i], out) && *out >= 1 && *out <= kMaxEventFrames; };
  auto optional_mods = [&](std::size_t i) { return n <= i || (n == i + 1 && parse_mods(w[i], &event->mods)); };
  if (verb == "move") {
    event->kind = EventKind::kMove;
    if (n != 3 || !number(1, &event->x1) || !number(2, &event->y1)) return "expected 'move X Y'";
  } else if (verb == "down" || verb == "up") {
    event->kind = verb == "down" ? EventKind::kDown : EventKind::kUp;
    if (n < 2 || (event->button = button_index(w[1])) < 0) return "expected '" + verb + " left|middle|right'";
    if (verb == "up" && n != 2) return "expected 'up BUTTON' (modifiers go with 'down')";
    if (!optional_mods(2)) return "bad modifiers '" + w[2] + "' (ctrl, shift, alt, super joined by '+')";
  } else if (verb == "drag") {
    event->kind = EventKind::kDrag;
    if (n < 6 || !number(1, &event->x1) || !number(2, &event->y1) || !number(3, &event->x2) ||
        !number(4, &event->y2) || !count(5, &event->frames))
      return "expected 'drag X1 Y1 X2 Y2 FRAMES [MODS]' with FRAMES from 1 to " + std::to_string(kMaxEventFrames);
    if (!optional_mods(6)) return "bad modifiers '" + w[6] + "' (ctrl, shift, alt, super joined by '+')";
  } else if (verb == "key") {
    event->kind = EventKind::kKey;
    event->frames = kKeyFrames;
    if (n < 2) return "expected 'key NAME [MODS]'";
    if ((event->key = key_code(w[1])) < 0) return "unknown key '" + w[1] + "'";
    if (!optional_mods(2)) return "bad modifiers '" + w[2] + "' (ctrl, shift, alt, super joined by '+')";
  } else if (verb == "wheel") {
    event->kind = EventKind::kWheel;
    if (n != 2 || !number(1, &event->wheel)) return "expected 'wheel CLICKS'";
  } else if (verb == "wait") {
    event->kind = EventKind::kWait;
    if (n != 2 || !count(1, &event->frames))
      return "expected 'wait FRAMES' with FRAMES from 1 to " + std::to_string(kMaxEventFrames);
  } else {
    return "unknown event '" + w[0] + "' (move, down, up, drag, key, wheel, wait)";
  }
  return "";
}

Mods merged(const Mods& a, const Mods& b) {
  return {a.ctrl || b.ctrl, a.shift || b.shift, a.alt || b.alt, a.super || b.super};
}

}  // namespace

int key_code(const std::string& name) {
  namespace k = ui::keys;
  const std::string n = lower(name);
  if (n.size() == 1 && n[0] >= 'a' && n[0] <= 'z') return k::kA + (n[0] - 'a');
  if (n.size() == 1 && n[0] >= '0' && n[0] <= '9') return k::k0 + (n[0] - '0');
  if (n.size() == 3 && n.compare(0, 2, "kp") == 0 && n[2] >= '0' && n[2] <= '9') return k::kKp0 + (n[2] - '0');
  if (n.size() >= 2 && n[0] == 'f') {
    int f = 0;
    if (parse_int(n.substr(1), &f) && f >= 1 && f <= 12) return k::kF1 + f - 1;
  }
  static const std::pair<const char*, int> kNamed[] = {
      {"space", k::kSpace},       {"escape", k::kEscape},     {"esc", k::kEscape},
      {"enter", k::kEnter},       {"return", k::kEnter},      {"tab", k::kTab},
      {"backspace", k::kBackspace}, {"delete", k::kDelete},   {"insert", k::kInsert},
      {"left", k::kLeft},         {"right", k::kRight},       {"up", k::kUp},
      {"down", k::kDown},         {"pageup", k::kPageUp},     {"pagedown", k::kPageDown},
      {"home", k::kHome},         {"end", k::kEnd},           {"minus", k::kMinus},
      {"period", k::kPeriod},     {"kpenter", k::kKpEnter},   {"kpminus", k::kKpSubtract},
      {"kpdecimal", k::kKpDecimal}};
  for (const auto& [word, code] : kNamed) {
    if (n == word) return code;
  }
  return -1;
}

StatusOr<std::vector<ScriptEvent>> parse_event_script(const std::string& text, const std::string& file) {
  std::vector<ScriptEvent> events;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    if (const std::size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream words_in(line);
    std::vector<std::string> words;
    for (std::string w; words_in >> w;) words.push_back(w);
    if (words.empty()) continue;
    ScriptEvent event;
    event.line = number;
    const std::string problem = parse_words(words, &event);
    if (!problem.empty()) {
      return invalid_input(file + ":" + std::to_string(number) + ": " + problem + ", got '" + line + "'.");
    }
    events.push_back(event);
  }
  return events;
}

StatusOr<std::vector<ScriptEvent>> read_event_script(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status(StatusCode::kNotFound, path + ": cannot read the event script (no such file?).");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return io_error(path + ": reading the event script failed.");
  return parse_event_script(text.str(), path);
}

EventPlayer::EventPlayer(std::vector<ScriptEvent> events) : events_(std::move(events)) {
  for (const ScriptEvent& e : events_) total_frames_ += e.frames;
}

ScriptedInput EventPlayer::next_frame() {
  state_.key_down = state_.key_up = -1;
  state_.wheel = 0.0;
  state_.mods = held_;
  if (done()) return state_;
  const ScriptEvent& e = events_[next_];
  const int k = ++frame_in_event_;  // 1 .. e.frames
  switch (e.kind) {
    case EventKind::kMove:
      state_.pointer_set = true;
      state_.x = e.x1, state_.y = e.y1;
      break;
    case EventKind::kDown:
      state_.buttons[e.button] = true;
      held_ = e.mods;
      state_.mods = held_;
      break;
    case EventKind::kUp:
      state_.buttons[e.button] = false;
      held_ = Mods{};  // the release frame itself still has them: a Ctrl-click ends as one
      break;
    case EventKind::kDrag: {
      const double t = double(k) / e.frames;
      state_.pointer_set = true;
      state_.x = e.x1 + t * (e.x2 - e.x1);
      state_.y = e.y1 + t * (e.y2 - e.y1);
      state_.mods = merged(held_, e.mods);  // for the drag's frames only
      break;
    }
    case EventKind::kKey:
      if (k == 1) {
        state_.key_down = e.key;
        state_.mods = merged(held_, e.mods);
      } else {
        state_.key_up = e.key;
      }
      break;
    case EventKind::kWheel:
      state_.wheel = e.wheel;
      break;
    case EventKind::kWait:
      break;
  }
  if (frame_in_event_ >= e.frames) {
    ++next_;
    frame_in_event_ = 0;
  }
  return state_;
}

}  // namespace untangle::app
