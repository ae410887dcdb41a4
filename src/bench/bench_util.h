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

// The benchmark programs' words. The value after the flag argv[i] (i moves onto it), or exit 2
// with "PROGRAM: FLAG needs a value" and the usage.
const char* value_of(const char* program, const char* usage, int argc, char** argv, int& i);
// The same as a number in [lo, hi], or exit 2 naming the flag, the range and the word.
double number_of(const char* program, const char* usage, int argc, char** argv, int& i, double lo, double hi);

}  // namespace untangle::bench
