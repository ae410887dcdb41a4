// Editor::open on hostile files: the sentence untangle-cli prints for the same file (both come
// from io::load_character), and what was open stays open, pose and all.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/glb_edit.h"
#include "ui/editor.h"

namespace untangle::ui {
namespace {

using test::GltfParts;

const char* kPose = UNTANGLE_BENCH_DIR "/unfold/pose_000.glb";

struct Hostile {
  std::string name;
  std::function<void(GltfParts&)> edit;
  std::string sentence;  // after "PATH: "
};

TEST(EditorOpen, HostileFilesGiveTheCliSentenceAndKeepWhatWasOpen) {
  const test::TempDir dir("editor-open");
  Editor editor(dir.path + "/state");
  ASSERT_TRUE(editor.open(kPose).is_ok());
  editor.select(editor.character().skeleton.find("LeftHand"));
  editor.rotate_selected(0, 0.2);
  const VecX pose = editor.pose();
  const int joints = editor.character().skeleton.joint_count();
  const bool dirty = editor.dirty();

  const Hostile cases[] = {
      {"joints",
       [](GltfParts& p) {
         for (int i = 0; i < 1200; ++i) {
           p.json["nodes"].push_back(nlohmann::json::object());
           p.json["skins"][0]["joints"].push_back(static_cast<int>(p.json["nodes"].size()) - 1);
         }
       },
       "its skin has 1222 joints, more than the 1000 Untangle takes (the joint limit; --max-joints N raises it)"},
      {"normal", [](GltfParts& p) { p.json["accessors"][1]["bufferView"] = 4; },
       "accessor 1 (NORMAL of mesh 0 'Body' primitive 0): buffer view 4 holds indices, not vertex data"},
      {"animations", [](GltfParts& p) { p.json["animations"] = nlohmann::json::object(); },
       "its top-level 'animations' is an object, where glTF 2.0 wants an array"}};
  for (const Hostile& h : cases) {
    GltfParts parts = GltfParts::read_glb(test::bench("rig.glb"));
    h.edit(parts);
    const std::string path = dir.path + "/" + h.name + ".glb";
    parts.write_glb(path);
    const Status s = editor.open(path);
    EXPECT_FALSE(s.is_ok()) << h.name;
    EXPECT_EQ(s.message(), path + ": " + h.sentence);
    EXPECT_EQ(editor.path(), kPose) << h.name;
    EXPECT_EQ(editor.dirty(), dirty) << h.name;
    EXPECT_EQ(editor.character().skeleton.joint_count(), joints) << h.name;
    EXPECT_TRUE((editor.pose().array() == pose.array()).all()) << h.name;
  }
}

}  // namespace
}  // namespace untangle::ui
