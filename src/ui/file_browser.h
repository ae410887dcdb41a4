#pragma once
// The file dialog's logic, without ImGui: one directory's folders and .glb/.gltf files (folders
// first, each group sorted by name, hidden entries left out), an optional name filter, going up and
// into folders, and turning what the user typed into the path to use. The modal in panels.cc only
// draws this.
#include <string>
#include <vector>

namespace untangle::ui {

struct BrowserEntry {
  std::string name;  // file or folder name, no trailing slash
  bool folder = false;
};

class FileBrowser {
 public:
  // Starts in the folder of `file` (a file's path, or a folder), or the working directory when
  // that folder does not exist. Always lists an absolute, normalized directory.
  void start_at(const std::string& file);
  // Lists `dir` (returns false and keeps the current listing when it cannot be read).
  bool set_directory(const std::string& dir);
  bool up();                             // to the parent folder (false at the root)
  bool enter(const std::string& folder);  // into a folder of the listing
  void refresh() { set_directory(dir_); }

  const std::string& directory() const { return dir_; }
  const std::vector<BrowserEntry>& entries() const { return entries_; }
  // Only entries whose name contains this (case-insensitive); folders are filtered too.
  void set_filter(const std::string& filter);
  const std::string& filter() const { return filter_; }
  std::vector<BrowserEntry> visible() const;

  // What OK opens or writes. A bare name is taken in the listed directory; anything with a path
  // separator (or ~/) is a path as typed: absolute, or relative to the working directory, as the
  // dialog always took it.
  std::string resolve(const std::string& typed) const;
  // The typed text names a folder (resolved as above): OK should enter it rather than open it.
  bool names_folder(const std::string& typed) const;

  static bool is_gltf(const std::string& name);  // .glb or .gltf, any case

 private:
  std::string dir_;
  std::string filter_;
  std::vector<BrowserEntry> entries_;
};

}  // namespace untangle::ui
