#pragma once
// Key codes as ImGui 1.86 sees them (io.KeysDown indices). They are GLFW's values, because the
// window feeds ImGui through the GLFW backend; the headless loop and the tests feed the same
// values, so src/ui needs no GLFW header.
namespace untangle::ui::keys {
constexpr int kSpace = 32, kMinus = 45, kPeriod = 46;
constexpr int k0 = 48, k1 = 49, k3 = 51, k7 = 55, k9 = 57;
constexpr int kA = 65, kC = 67, kF = 70, kG = 71, kO = 79, kP = 80, kR = 82, kS = 83, kV = 86, kX = 88, kY = 89,
              kZ = 90;
constexpr int kEscape = 256, kEnter = 257, kTab = 258, kBackspace = 259, kInsert = 260, kDelete = 261;
constexpr int kRight = 262, kLeft = 263, kDown = 264, kUp = 265, kPageUp = 266, kPageDown = 267;
constexpr int kHome = 268, kEnd = 269;
constexpr int kF1 = 290, kF12 = 301;
// The numpad: digits kKp0..kKp9 in order, then the operators.
constexpr int kKp0 = 320, kKp1 = 321, kKp3 = 323, kKp5 = 325, kKp7 = 327, kKp9 = 329;
constexpr int kKpDecimal = 330, kKpSubtract = 333, kKpEnter = 335;
constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342;
}  // namespace untangle::ui::keys
