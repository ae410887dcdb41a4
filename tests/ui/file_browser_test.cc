// The file dialog's browser on a temporary directory (listing, filter, up/enter, typed names and
// paths), and the "Poses" menu: the library is found and opening a pose changes the pose.
#include "ui/file_browser.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ui/panels.h"
#include "ui/pose_library.h"

namespace untangle::ui {
namespace {

namespace fs = std::filesystem;

class FileBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("untangle_browser_test_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "poses" / "deep");
    fs::create_directories(root_ / "Characters");
    fs::create_directories(root_ / ".hidden");
    for (const char* f : {"b_pose.glb", "A_pose.GLB", "scene.gltf", "notes.txt", "image.png", ".secret.glb",
                          "poses/inner.glb", "poses/deep/deepest.gltf"}) {
      std::ofstream(root_ / f) << "x";
    }
  }
  void TearDown() override { fs::remove_all(root_); }
  static std::vector<std::string> names(const std::vector<BrowserEntry>& entries) {
    std::vector<std::string> out;
    for (const BrowserEntry& e : entries) out.push_back(e.name + (e.folder ? "/" : ""));
    return out;
  }
  fs::path root_;
};

TEST_F(FileBrowserTest, ListsFoldersThenGltfFilesSortedWithoutHiddenOrOtherFiles) {
  FileBrowser b;
  ASSERT_TRUE(b.set_directory(root_.string()));
  EXPECT_EQ(names(b.entries()),
            (std::vector<std::string>{"Characters/", "poses/", "A_pose.GLB", "b_pose.glb", "scene.gltf"}));
  EXPECT_TRUE(FileBrowser::is_gltf("x.GlTf"));
  EXPECT_FALSE(FileBrowser::is_gltf("glb"));
  EXPECT_FALSE(FileBrowser::is_gltf("x.glb.txt"));
}

TEST_F(FileBrowserTest, FilterKeepsMatchingNamesCaseInsensitively) {
  FileBrowser b;
  b.set_directory(root_.string());
  b.set_filter("POSE");
  EXPECT_EQ(names(b.visible()), (std::vector<std::string>{"poses/", "A_pose.GLB", "b_pose.glb"}));
  b.set_filter("zzz");
  EXPECT_TRUE(b.visible().empty());
  b.set_filter("");
  EXPECT_EQ(b.visible().size(), 5u);
}

TEST_F(FileBrowserTest, StartsInTheCurrentFilesFolderAndNavigatesUpAndIntoFolders) {
  FileBrowser b;
  b.start_at((root_ / "poses" / "inner.glb").string());
  EXPECT_EQ(b.directory(), (root_ / "poses").string());
  EXPECT_EQ(names(b.entries()), (std::vector<std::string>{"deep/", "inner.glb"}));
  ASSERT_TRUE(b.enter("deep"));
  EXPECT_EQ(b.directory(), (root_ / "poses" / "deep").string());
  EXPECT_EQ(names(b.entries()), (std::vector<std::string>{"deepest.gltf"}));
  EXPECT_FALSE(b.enter("nope"));
  EXPECT_FALSE(b.enter("deepest.gltf")) << "a file is not a folder";
  ASSERT_TRUE(b.up());
  ASSERT_TRUE(b.up());
  EXPECT_EQ(b.directory(), root_.string());
  // A file that does not exist yet (Save as...) still starts in its folder; a missing folder
  // falls back to the working directory; a relative path is listed absolute.
  b.start_at((root_ / "Characters" / "new_pose.glb").string());
  EXPECT_EQ(b.directory(), (root_ / "Characters").string());
  b.start_at((root_ / "missing" / "x.glb").string());
  EXPECT_EQ(fs::path(b.directory()), fs::current_path());
  b.start_at("");
  EXPECT_EQ(fs::path(b.directory()), fs::current_path());
  EXPECT_FALSE(b.set_directory((root_ / "missing").string()));
  EXPECT_EQ(fs::path(b.directory()), fs::current_path()) << "a failed listing keeps the old one";
  // Up stops at the root.
  b.set_directory("/");
  EXPECT_FALSE(b.up());
}

TEST_F(FileBrowserTest, TypedNamesAreInTheListedFolderTypedPathsAsTyped) {
  FileBrowser b;
  b.set_directory((root_ / "poses").string());
  EXPECT_EQ(b.resolve("inner.glb"), (root_ / "poses" / "inner.glb").string());
  EXPECT_EQ(b.resolve("new.glb"), (root_ / "poses" / "new.glb").string());
  EXPECT_EQ(b.resolve("/abs/path/x.glb"), "/abs/path/x.glb");
  EXPECT_EQ(b.resolve("assets/poses/lotus.glb"), "assets/poses/lotus.glb") << "relative to the working directory";
  EXPECT_TRUE(b.names_folder("deep"));
  EXPECT_TRUE(b.names_folder(".."));
  EXPECT_TRUE(b.names_folder(root_.string() + "/Characters"));
  EXPECT_FALSE(b.names_folder("inner.glb"));
  EXPECT_FALSE(b.names_folder("new.glb"));
}

TEST(PosesMenuTest, ListsTheLibraryAndOpeningAPoseChangesThePose) {
  Panels panels;
  Viewport viewport;
  // The working directory first (the tests run in the project root), then the built-in dir.
  panels.asset_dirs = {"no_such_dir", "assets", UNTANGLE_SOURCE_DIR "/assets"};
  const std::vector<PoseEntry>& poses = panels.pose_library();
  ASSERT_GE(poses.size(), 10u);
  for (const PoseEntry& p : poses) {
    EXPECT_EQ(fs::path(p.path).extension(), ".glb");
    EXPECT_EQ(p.label.find('_'), std::string::npos) << p.label;
  }
  EXPECT_EQ(fs::path(poses.front().path).parent_path(), fs::path("assets/poses"));
  // Found through the built-in dir when the working directory has none.
  EXPECT_GE(find_pose_library({"no_such_dir", UNTANGLE_SOURCE_DIR "/assets"}).size(), 10u);
  EXPECT_TRUE(find_pose_library({"no_such_dir"}).empty());

  Editor editor;
  panels.open_file(editor, viewport, poses[0].path);
  ASSERT_TRUE(editor.has_character()) << (editor.messages().empty() ? "" : editor.messages()[0]);
  EXPECT_EQ(editor.path(), poses[0].path);
  const VecX first = editor.pose();
  panels.open_file(editor, viewport, poses[1].path);
  EXPECT_EQ(editor.path(), poses[1].path);
  EXPECT_GT((editor.pose() - first).norm(), 0.1) << "another pose of the library";
  EXPECT_TRUE(editor.messages().empty());
  // The same error handling as File > Open: a message naming the file, and the pose stays.
  const VecX second = editor.pose();
  panels.open_file(editor, viewport, "assets/poses/no_such_pose.glb");
  ASSERT_EQ(editor.messages().size(), 1u);
  EXPECT_NE(editor.messages()[0].find("no_such_pose.glb"), std::string::npos);
  EXPECT_EQ(editor.path(), poses[1].path);
  EXPECT_TRUE(editor.pose().isApprox(second));
}

}  // namespace
}  // namespace untangle::ui
