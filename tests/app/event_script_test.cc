// The --events script (app/event_script.h): what each line means frame by frame, and bad lines
// named by file and line.
#include "app/event_script.h"

#include <gtest/gtest.h>

#include "app/frame_loop.h"
#include "ui/keys.h"

namespace untangle::app {
namespace {

std::vector<ScriptEvent> parse(const std::string& text) {
  auto events = parse_event_script(text, "s.txt");
  EXPECT_TRUE(events.is_ok()) << events.status().message();
  return events.is_ok() ? *events : std::vector<ScriptEvent>{};
}

// How long a run is: a window with no frames, script or --seconds runs until closed; --seconds
// alone ends it too (after its time, at least one frame), and a script always plays whole.
TEST(EventScript, TheRunEndsAfterItsFramesItsScriptOrItsSeconds) {
  RunOptions window;
  EXPECT_EQ(planned_frames(window), 0) << "until closed";
  RunOptions timed = window;
  timed.seconds = 8.0;
  EXPECT_EQ(planned_frames(timed), 1);
  RunOptions scripted = timed;
  scripted.events = parse("wait 30\n");
  scripted.has_events = true;
  EXPECT_EQ(planned_frames(scripted), 30);
  scripted.frames = 100;
  EXPECT_EQ(planned_frames(scripted), 100);
}

TEST(EventScript, ADragMovesThePointerAlongTheLineWithTheButtonHeld) {
  EventPlayer player(parse("move 10 20  # start\n\ndown left\ndrag 10 20 50 60 4\nup left\n"));
  EXPECT_EQ(player.total_frames(), 1 + 1 + 4 + 1);
  ScriptedInput in = player.next_frame();
  EXPECT_TRUE(in.pointer_set);
  EXPECT_EQ(in.x, 10.0);
  EXPECT_FALSE(in.buttons[0]);
  in = player.next_frame();
  EXPECT_TRUE(in.buttons[0]);
  in = player.next_frame();
  EXPECT_DOUBLE_EQ(in.x, 20.0);  // a quarter of the way
  EXPECT_DOUBLE_EQ(in.y, 30.0);
  EXPECT_TRUE(in.buttons[0]) << "buttons stay as they are";
  for (int i = 0; i < 3; ++i) in = player.next_frame();
  EXPECT_DOUBLE_EQ(in.x, 50.0);
  EXPECT_DOUBLE_EQ(in.y, 60.0);
  in = player.next_frame();
  EXPECT_FALSE(in.buttons[0]);
  EXPECT_TRUE(player.done());
}

TEST(EventScript, AKeyIsPressedInOneFrameAndReleasedInTheNextWithItsModifiers) {
  EventPlayer player(parse("key Z ctrl+shift\nkey kp1\ndown right alt\nwait 2\nup right\n"));
  ScriptedInput in = player.next_frame();
  EXPECT_EQ(in.key_down, ui::keys::kZ);
  EXPECT_TRUE(in.mods.ctrl && in.mods.shift && !in.mods.alt);
  in = player.next_frame();
  EXPECT_EQ(in.key_up, ui::keys::kZ);
  EXPECT_FALSE(in.mods.ctrl);
  EXPECT_EQ(player.next_frame().key_down, ui::keys::kKp1);
  player.next_frame();
  in = player.next_frame();
  EXPECT_TRUE(in.buttons[1]);
  EXPECT_TRUE(in.mods.alt) << "a down's modifiers are held until its up";
  in = player.next_frame();
  EXPECT_TRUE(in.mods.alt);
  EXPECT_EQ(in.key_down, -1);
  player.next_frame();
  in = player.next_frame();
  EXPECT_FALSE(in.buttons[1]);
  EXPECT_FALSE(player.next_frame().mods.alt);
}

TEST(EventScript, BadLinesAreNamedByFileAndLine) {
  const char* bad[] = {"jump 1 2", "move 1", "move 1 2 3", "move 1 x", "down sideways", "up left ctrl",
                       "drag 1 2 3 4 0", "drag 1 2 3 4 5 hyper", "key nosuchkey", "wait -1", "wait 2.5",
                       "wheel", "move nan 2", "move 1e999 2"};
  for (const char* line : bad) {
    auto events = parse_event_script(std::string("wait 1\n") + line + "\n", "s.txt");
    ASSERT_FALSE(events.is_ok()) << line;
    EXPECT_EQ(events.status().code(), StatusCode::kInvalidInput);
    EXPECT_EQ(events.status().message().rfind("s.txt:2: ", 0), 0u) << events.status().message();
  }
  EXPECT_FALSE(read_event_script("/nonexistent/events.txt").is_ok());
}

TEST(EventScript, KeyNamesAsScriptsSpellThem) {
  EXPECT_EQ(key_code("g"), ui::keys::kG);
  EXPECT_EQ(key_code("R"), ui::keys::kR);
  EXPECT_EQ(key_code("0"), ui::keys::k0);
  EXPECT_EQ(key_code("kp5"), ui::keys::kKp5);
  EXPECT_EQ(key_code("Escape"), ui::keys::kEscape);
  EXPECT_EQ(key_code("pagedown"), ui::keys::kPageDown);
  EXPECT_EQ(key_code("f13"), -1);
  EXPECT_EQ(key_code("kp"), -1);
}

}  // namespace
}  // namespace untangle::app
