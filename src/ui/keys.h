#pragma once
// Key codes as ImGui 1.86 sees them (io.KeysDown indices). They are GLFW's values, because the
// window feeds ImGui through the GLFW backend; the headless loop and the tests feed the same
// values, so src/ui needs no GLFW header.
namespace untangle::ui::keys {
constexpr int kSpace = 32;
constexpr int k1 = 49, k3 = 51, k7 = 55;
constexpr int kA = 65, kC = 67, kF = 70, kO = 79, kP = 80, kS = 83, kV = 86, kX = 88, kY = 89, kZ = 90;
constexpr int kEscape = 256, kEnter = 257, kTab = 258, kBackspace = 259, kInsert = 260, kDelete = 261;
constexpr int kRight = 262, kLeft = 263, kDown = 264, kUp = 265, kPageUp = 266, kPageDown = 267;
constexpr int kHome = 268, kEnd = 269;
constexpr int kKp1 = 321, kKp3 = 323, kKp7 = 327, kKpEnter = 335;
constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342;
}  // namespace untangle::ui::keys
