#pragma once
// The editor's one frame loop, for the window and headless alike: start-up flags (file, pins,
// selection, interpolation, Play), scripted input played over the platform's real events, the
// frames, then the outputs (--joints-json after the first frame, --screenshot of the last,
// --save-pose after it).
#include <string>

#include "app/platform.h"
#include "app/run.h"

namespace untangle::app {

class EditorApp;

// How many frames a run takes: at least options.frames, always the whole script; a window with
// neither runs until it is closed (0).
int planned_frames(const RunOptions& options);

// Runs the loop on `platform` (its GL context current) and returns the exit code: 0, 2 when a
// file given on the command line could not be read or an output could not be written, 3 when
// the renderer could not start.
int run_frame_loop(Platform& platform, const RunOptions& options);

// {"JointName": [x, y], ...}: each joint of the shown pose in pixels from the top left of a
// width x height view (the --joints-json file).
std::string joints_json(EditorApp& app, int width, int height);

}  // namespace untangle::app
