#include "cli/report.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace untangle::cli {

struct Summary::Impl {
  nlohmann::ordered_json object = nlohmann::ordered_json::object();
};

Summary::Summary() : impl_(new Impl) {}
Summary::~Summary() { delete impl_; }

void Summary::set(const std::string& key, double value) {
  // JSON has no infinity: an energy of a touching pose is written as null.
  if (std::isfinite(value))
    impl_->object[key] = value;
  else
    impl_->object[key] = nullptr;
}
void Summary::set(const std::string& key, int value) { impl_->object[key] = value; }
void Summary::set(const std::string& key, bool value) { impl_->object[key] = value; }
void Summary::set(const std::string& key, const std::string& value) { impl_->object[key] = value; }
void Summary::set(const std::string& key, const std::vector<std::string>& values) { impl_->object[key] = values; }
void Summary::append(const std::string& key, const Summary& item) {
  nlohmann::ordered_json& list = impl_->object[key];
  if (!list.is_array()) list = nlohmann::ordered_json::array();
  list.push_back(item.impl_->object);
}
std::string Summary::json() const { return impl_->object.dump(); }

int report_error(const Status& status, bool json) {
  const int code = status.code() == StatusCode::kSolverFailed ? kExitSolverFailed : kExitBadInput;
  if (json) {
    Summary s;
    s.set("ok", false);
    s.set("error", status.message());
    std::printf("%s\n", s.json().c_str());
  }
  std::fprintf(stderr, "untangle-cli: %s\n", status.message().c_str());
  return code;
}

int report(const Summary& summary, const std::string& human, bool json, int code) {
  if (json)
    std::printf("%s\n", summary.json().c_str());
  else
    std::printf("%s\n", human.c_str());
  return code;
}

}  // namespace untangle::cli
