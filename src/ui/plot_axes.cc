#include "ui/plot_axes.h"

#include <cmath>
#include <cstdio>

namespace untangle::ui {

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
  std::vector<double> ticks;
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo || max_ticks < 2) return ticks;
  const double raw = (hi - lo) / (max_ticks - 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double spacing = 10.0 * power;
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) {
      spacing = m * power;
      break;
    }
  }
  // Rounding: a tick within a millionth of a spacing of the range still counts as inside.
  const double slack = 1e-6 * spacing;
  for (double v = std::ceil((lo - slack) / spacing) * spacing; v <= hi + slack; v += spacing)
    ticks.push_back(std::abs(v) < slack ? 0.0 : v);
  return ticks;
}

std::string tick_label(double value, double spacing) {
  char text[32];
  const double magnitude = std::abs(value);
  if (magnitude >= 1e5) {
    std::snprintf(text, sizeof(text), "%.0e", value);
  } else {
    const int decimals = spacing >= 1.0 ? 0 : int(std::ceil(-std::log10(spacing) - 1e-9));
    std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  }
  return text;
}

}  // namespace untangle::ui
