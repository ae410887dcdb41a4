#include "ui/file_browser.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>

namespace untangle::ui {
namespace fs = std::filesystem;
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string normalized_absolute(const fs::path& p) {
  std::error_code ec;
  fs::path a = fs::absolute(p, ec);
  if (ec) a = p;
  a = a.lexically_normal();
  std::string s = a.string();
  // "/a/b/" -> "/a/b" (but keep "/").
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

}  // namespace

bool FileBrowser::is_gltf(const std::string& name) {
  const std::string n = lower(name);
  auto ends = [&](const char* suffix) {
    const std::size_t k = std::char_traits<char>::length(suffix);
    return n.size() > k && n.compare(n.size() - k, k, suffix) == 0;
  };
  return ends(".glb") || ends(".gltf");
}

void FileBrowser::start_at(const std::string& file) {
  std::error_code ec;
  fs::path p = file.empty() ? fs::current_path(ec) : fs::path(file);
  if (!fs::is_directory(p, ec)) p = p.parent_path();
  if (p.empty()) p = ".";
  if (!set_directory(p.string())) set_directory(fs::current_path(ec).string());
}

bool FileBrowser::set_directory(const std::string& dir) {
  const std::string abs = normalized_absolute(dir);
  std::error_code ec;
  fs::directory_iterator it(abs, fs::directory_options::skip_permission_denied, ec);
  if (ec) return false;
  std::vector<BrowserEntry> folders, files;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code ec2;
    if (it->is_directory(ec2)) folders.push_back({name, true});
    else if (is_gltf(name)) files.push_back({name, false});
  }
  auto by_name = [](const BrowserEntry& a, const BrowserEntry& b) {
    const std::string la = lower(a.name), lb = lower(b.name);
    return la != lb ? la < lb : a.name < b.name;
  };
  std::sort(folders.begin(), folders.end(), by_name);
  std::sort(files.begin(), files.end(), by_name);
  entries_ = std::move(folders);
  entries_.insert(entries_.end(), files.begin(), files.end());
  dir_ = abs;
  return true;
}

bool FileBrowser::up() {
  const fs::path p(dir_);
  if (!p.has_parent_path() || p.parent_path() == p) return false;
  return set_directory(p.parent_path().string());
}

bool FileBrowser::enter(const std::string& folder) {
  for (const BrowserEntry& e : entries_) {
    if (e.folder && e.name == folder) return set_directory((fs::path(dir_) / folder).string());
  }
  return false;
}

void FileBrowser::set_filter(const std::string& filter) { filter_ = filter; }

std::vector<BrowserEntry> FileBrowser::visible() const {
  if (filter_.empty()) return entries_;
  const std::string f = lower(filter_);
  std::vector<BrowserEntry> out;
  for (const BrowserEntry& e : entries_)
    if (lower(e.name).find(f) != std::string::npos) out.push_back(e);
  return out;
}

std::string FileBrowser::resolve(const std::string& typed) const {
  if (typed.empty()) return dir_;
  if (typed == "~" || typed.rfind("~/", 0) == 0) {
    const char* home = std::getenv("HOME");
    return std::string(home ? home : "") + typed.substr(1);
  }
  if (typed.find('/') != std::string::npos) return typed;  // a path as typed
  if (typed == "..") return fs::path(dir_).parent_path().string();
  return (fs::path(dir_) / typed).string();
}

bool FileBrowser::names_folder(const std::string& typed) const {
  std::error_code ec;
  return fs::is_directory(resolve(typed), ec);
}

}  // namespace untangle::ui
