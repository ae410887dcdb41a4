// The BVH reader: channel orders and counts as the file lists them, values row by row, and every
// malformed file refused with its name and line.
#include "io/bvh_read.h"

#include <gtest/gtest.h>

#include "support/bvh_take.h"

namespace untangle::io {
namespace {

constexpr const char* kSmall =
    "HIERARCHY\n"
    "ROOT Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Left Leg\n"
    "  {\n"
    "    OFFSET 1 -2 0\n"
    "    CHANNELS 3 Yrotation Xrotation Zrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -3 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.0333333\n"
    "1 2 3 90 0 0 0 0 0\n"
    "0 0 0 0 0 0 0 90 0\n";

std::string with(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(BvhRead, ReadsTheHierarchyChannelsAndRows) {
  auto take = parse_bvh(kSmall, "small.bvh");
  ASSERT_TRUE(take.is_ok()) << take.status().message();
  ASSERT_EQ(take->joints.size(), 2u);
  EXPECT_EQ(take->joints[1].name, "Left Leg");  // names may hold spaces
  EXPECT_EQ(take->joints[1].parent, 0);
  EXPECT_TRUE(take->joints[1].has_end);
  EXPECT_EQ(take->joints[1].end_offset, Vec3(0, -3, 0));
  EXPECT_EQ(take->values_per_frame, 9);
  EXPECT_EQ(take->joints[1].first_value, 6);
  EXPECT_EQ(take->frame_count, 2);
  EXPECT_NEAR(take->frame_time, 0.0333333, 1e-12);
  EXPECT_EQ(bvh_local_translation(*take, 0, 0), Vec3(1, 2, 3));
  // Frame 0: the root turned 90 degrees about Z (its first rotation channel).
  EXPECT_TRUE((bvh_local_rotation(*take, 0, 0) * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-12));
  // Frame 1: the leg's second channel is Xrotation.
  EXPECT_TRUE((bvh_local_rotation(*take, 1, 1) * Vec3::UnitY()).isApprox(Vec3::UnitZ(), 1e-12));
}

TEST(BvhRead, WindowsLineEndsAndTabsReadTheSame) {
  std::string crlf;
  for (const char c : std::string(kSmall)) crlf += c == '\n' ? std::string("\r\n") : c == ' ' ? std::string("\t") : std::string(1, c);
  auto a = parse_bvh(kSmall, "unix.bvh");
  auto b = parse_bvh(crlf, "windows.bvh");
  ASSERT_TRUE(b.is_ok()) << b.status().message();
  EXPECT_EQ(b->joints[1].name, "Left\tLeg");
  EXPECT_EQ(a->values, b->values);
  auto bad = parse_bvh(crlf.substr(0, crlf.rfind("0\t0\t0")), "windows.bvh");
  ASSERT_FALSE(bad.is_ok());
  EXPECT_NE(bad.status().message().find("windows.bvh:20: frame 1 has"), std::string::npos) << bad.status().message();
}

TEST(BvhRead, RotationsMultiplyInTheFileOrder) {
  // The same two angles in swapped channel order give the rotation multiplied the other way.
  const std::string xz = with(kSmall, "Yrotation Xrotation Zrotation", "Xrotation Zrotation Yrotation");
  const std::string zx = with(kSmall, "Yrotation Xrotation Zrotation", "Zrotation Xrotation Yrotation");
  auto a = parse_bvh(with(xz, "0 0 0 0 0 0 0 90 0", "0 0 0 0 0 0 30 60 0"), "xz.bvh");
  auto b = parse_bvh(with(zx, "0 0 0 0 0 0 0 90 0", "0 0 0 0 0 0 60 30 0"), "zx.bvh");
  ASSERT_TRUE(a.is_ok() && b.is_ok());
  const Quat rx(Eigen::AngleAxisd(30 * kDegToRad, Vec3::UnitX())), rz(Eigen::AngleAxisd(60 * kDegToRad, Vec3::UnitZ()));
  EXPECT_TRUE(bvh_local_rotation(*a, 1, 1).isApprox(rx * rz, 1e-12));
  EXPECT_TRUE(bvh_local_rotation(*b, 1, 1).isApprox(rz * rx, 1e-12));
}

TEST(BvhRead, ReadsTheProjectsTakeInEveryChannelOrder) {
  for (const char* order : {"ZXY", "XYZ", "YZX"}) {
    test::TakeOptions options;
    options.order = order;
    options.frames = 10;
    auto take = parse_bvh(test::bvh_text(options), "take.bvh");
    ASSERT_TRUE(take.is_ok()) << order << ": " << take.status().message();
    EXPECT_EQ(take->joints.size(), test::take_skeleton().size());
    EXPECT_EQ(take->values_per_frame, 6 + 3 * (static_cast<int>(take->joints.size()) - 1));
  }
}

struct BadCase {
  const char* what;
  std::string text;
  const char* message;  // expected inside the error, after "bad.bvh:"
};

TEST(BvhRead, RefusesMalformedFilesNamingFileAndLine) {
  const std::vector<BadCase> cases = {
      {"truncated rows", with(kSmall, "0 0 0 0 0 0 0 90 0\n", ""), "bad.bvh:20: the file ends after 1 of 2 frames"},
      {"short row", with(kSmall, "1 2 3 90 0 0 0 0 0", "1 2 3 90 0 0 0 0"), "bad.bvh:19: frame 0 has 8 values, the hierarchy has 9"},
      {"long row", with(kSmall, "1 2 3 90 0 0 0 0 0", "1 2 3 90 0 0 0 0 0 0"), "bad.bvh:19: frame 0 has 10 values"},
      {"extra row", std::string(kSmall) + "0 0 0 0 0 0 0 0 0\n", "bad.bvh:21: more rows than the 2 frames"},
      {"a word in a row", with(kSmall, "1 2 3 90", "1 2 x 90"), "bad.bvh:19: frame 0 has a value 'x'"},
      {"nan", with(kSmall, "1 2 3 90", "1 2 nan 90"), "bad.bvh:19"},
      {"4 channels", with(kSmall, "CHANNELS 3 Yrotation", "CHANNELS 4 Yrotation"), "bad.bvh:9: joint 'Left Leg' has CHANNELS '4'"},
      {"root with 3", with(kSmall, "CHANNELS 6 Xposition Yposition Zposition", "CHANNELS 3"), "bad.bvh:5: the root 'Hips' needs 6"},
      {"unknown channel", with(kSmall, "Yrotation Xrotation Zrotation", "Wrotation Xrotation Zrotation"), "bad.bvh:9: joint 'Left Leg' has an unknown channel 'Wrotation'"},
      {"repeated channel", with(kSmall, "Yrotation Xrotation Zrotation", "Yrotation Yrotation Zrotation"), "bad.bvh:9: joint 'Left Leg' lists channel 'Yrotation' twice"},
      {"no rotations", with(kSmall, "Zrotation Xrotation Yrotation", "Zrotation Xrotation Xposition"), "bad.bvh:5: joint 'Hips' lists channel 'Xposition' twice"},
      {"short offset", with(kSmall, "OFFSET 1 -2 0", "OFFSET 1 -2"), "bad.bvh:9: OFFSET needs three numbers, found 'CHANNELS'"},
      {"huge frame count", with(kSmall, "Frames: 2", "Frames: 900000000"), "bad.bvh:17: the take has 900000000 frames of 9 values, more than the 10000000"},
      {"no frames", with(kSmall, "Frames: 2", "Frames: 0"), "bad.bvh:17: Frames must be a whole number"},
      {"zero frame time", with(kSmall, "Frame Time: 0.0333333", "Frame Time: 0"), "bad.bvh:18: Frame Time must be seconds"},
      {"no MOTION", with(kSmall, "MOTION", "MOTOIN"), "bad.bvh:16: expected MOTION after the hierarchy, found 'MOTOIN'"},
      {"unclosed joint", std::string(kSmall).substr(0, std::string(kSmall).find("  }\n}\n")), "bad.bvh:14: the file ends inside joint 'Left Leg'"},
      {"not a BVH", "glTF binary", "bad.bvh:1: a BVH file starts with HIERARCHY"},
      {"empty", "", "bad.bvh:1: a BVH file starts with HIERARCHY"},
  };
  for (const BadCase& c : cases) {
    auto take = parse_bvh(c.text, "bad.bvh");
    ASSERT_FALSE(take.is_ok()) << c.what;
    EXPECT_NE(take.status().message().find(c.message), std::string::npos) << c.what << ": " << take.status().message();
  }
}

TEST(BvhRead, RefusesMoreThanAThousandJoints) {
  // A chain of 1001 joints: deep nesting is read without recursion, then refused at the bound.
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int j = 1; j <= kMaxBvhJoints; ++j) text += "JOINT J" + std::to_string(j) + "\n{\nOFFSET 0 1 0\nCHANNELS 3 Zrotation Xrotation Yrotation\n";
  auto take = parse_bvh(text, "deep.bvh");
  ASSERT_FALSE(take.is_ok());
  EXPECT_NE(take.status().message().find("deep.bvh:" + std::to_string(5 + 4 * kMaxBvhJoints - 3) + ": more than 1000 joints"),
            std::string::npos)
      << take.status().message();
}

TEST(BvhRead, AMissingFileIsNamed) {
  auto take = read_bvh("/nonexistent/take.bvh");
  ASSERT_FALSE(take.is_ok());
  EXPECT_NE(take.status().message().find("/nonexistent/take.bvh"), std::string::npos);
}

}  // namespace
}  // namespace untangle::io
