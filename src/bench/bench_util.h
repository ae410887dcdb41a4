#pragma once
// What both tables of untangle-bench share: the clock, medians, and the benchmark's files.
#include <chrono>
#include <string>
#include <vector>

#include "io/character.h"

namespace untangle::bench {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t);

// The middle value (the mean of the two middle ones for an even count); 0 for none.
double median(std::vector<double> v);

// Loads a benchmark file without its skin mesh (io::LoadParts), or exits 2 naming it: a missing
// benchmark leaves nothing to measure.
io::Character load_or_die(const std::string& path);

// DIR/FOLDER/pose_00I.glb
std::string pose_file(const std::string& dir, const char* folder, int i);

}  // namespace untangle::bench
