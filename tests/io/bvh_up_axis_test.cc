// A take written z up (as some tools write BVH) imports standing along z, and the clip's planted
// feet are found along the character's own up axis: the same joints at the same frames as the
// same take written y up — the feet, never the hand that hangs still at the side (in a z-up take
// the hand, reaching forward, is what lies lowest along y).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "glb_edit.h"
#include "io/bvh_import.h"
#include "rig/up_axis.h"
#include "solver/repair.h"
#include "support/bvh_take.h"

namespace untangle::io {
namespace {

Character standing_take(bool z_up, const std::string& dir) {
  test::TakeOptions options;
  options.walk = false;
  options.hand_through_torso = false;
  options.z_up = z_up;
  const std::string path = dir + (z_up ? "/z_up.bvh" : "/y_up.bvh");
  const std::string text = test::bvh_text(options);
  test::write_bytes(path, std::vector<uint8_t>(text.begin(), text.end()));
  auto ch = load_character(path);
  EXPECT_TRUE(ch.is_ok()) << ch.status().message();
  return std::move(*ch);
}

// Per key, the names of the joints planted then, sorted.
std::vector<std::vector<std::string>> planted_names(const Character& ch) {
  const std::vector<std::vector<int>> planted = solver::planted_joints(ch.skeleton, ch.animations.at(0).keys);
  std::vector<std::vector<std::string>> names(planted.size());
  for (size_t k = 0; k < planted.size(); ++k) {
    for (const int j : planted[k]) names[k].push_back(ch.skeleton.joint(j).name);
    std::sort(names[k].begin(), names[k].end());
  }
  return names;
}

TEST(BvhUpAxis, PlantedFeetFollowTheTakesUpAxis) {
  const std::string dir = test::make_temp_dir("bvh-up");
  const Character y_up = standing_take(false, dir), z_up = standing_take(true, dir);
  EXPECT_EQ(rig::up_axis(y_up.skeleton), Vec3::UnitY());
  EXPECT_EQ(rig::up_axis(z_up.skeleton), Vec3::UnitZ());

  const std::vector<std::vector<std::string>> along_y = planted_names(y_up), along_z = planted_names(z_up);
  ASSERT_EQ(along_z.size(), along_y.size());
  EXPECT_EQ(along_z, along_y) << "the same take, turned, plants the same joints";
  for (size_t k = 0; k < along_z.size(); ++k) {
    const std::vector<std::string>& names = along_z[k];
    for (const char* toe : {"LeftToeBase", "RightToeBase"})
      EXPECT_NE(std::find(names.begin(), names.end(), toe), names.end()) << toe << " at key " << k;
    for (const std::string& name : names)
      EXPECT_TRUE(name.find("Foot") != std::string::npos || name.find("Toe") != std::string::npos)
          << name << " is planted at key " << k << ": only feet stand on the ground";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace untangle::io
