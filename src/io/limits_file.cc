// read_limits_file: joint limits from a small JSON file (untangle-cli --limits).
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/character.h"

namespace untangle::io {

namespace {
// A limits file names a few dozen joints; anything far larger is not one.
constexpr std::streamoff kMaxLimitsFileBytes = 1 << 20;
}  // namespace

StatusOr<std::vector<LimitOverride>> read_limits_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return invalid_input(path + ": cannot open the limits file");
  const std::streamoff size = in.tellg();
  if (size < 0 || size > kMaxLimitsFileBytes) return invalid_input(path + ": not a limits file (larger than 1 MB)");
  in.seekg(0);
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, /*allow_exceptions=*/false);
  if (json.is_discarded() || !json.is_object())
    return invalid_input(path + ": a limits file is one JSON object: {\"JointName\": [[xlo, xhi], [ylo, yhi], [zlo, zhi]], ...} in degrees");
  std::vector<LimitOverride> out;
  for (const auto& [name, value] : json.items()) {
    const Status bad = invalid_input(path + ": the limits of '" + name +
                                     "' must be [[xlo, xhi], [ylo, yhi], [zlo, zhi]] in degrees with lo <= hi");
    if (!value.is_array() || value.size() != 3) return bad;
    LimitOverride o;
    o.joint = name;
    for (int a = 0; a < 3; ++a) {
      const auto& range = value[a];
      if (!range.is_array() || range.size() != 2 || !range[0].is_number() || !range[1].is_number()) return bad;
      const double lo = range[0].get<double>(), hi = range[1].get<double>();
      if (!std::isfinite(lo) || !std::isfinite(hi) || lo > hi) return bad;
      o.limits[a].lo = lo * kDegToRad;
      o.limits[a].hi = hi * kDegToRad;
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace untangle::io
