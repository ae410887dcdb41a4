#pragma once
// Axis ticks for the panels' plots and the timeline (ImGui 1.86 has no plotting axes): "nice"
// values (1, 2 or 5 times a power of ten) that cover a range with a readable number of ticks.
#include <string>
#include <vector>

namespace untangle::ui {

// Tick values inside [lo, hi], at most max_ticks (>= 2) of them, evenly spaced by 1, 2 or 5 x 10^k.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);

// A tick's label with as many decimals as the spacing needs ("0.5", "20", "1e+03" for big ones).
std::string tick_label(double value, double spacing);

}  // namespace untangle::ui
