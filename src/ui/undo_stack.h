#pragma once
// Undo/redo of pose edits. Every entry is a whole editable state (pose + pins): a pose is a few
// hundred bytes, so snapshots are simpler and safer than inverse operations, and the bound on the
// number of entries bounds the memory.
#include <cstddef>
#include <deque>
#include <optional>
#include <vector>

#include "core/types.h"
#include "rig/pin.h"

namespace untangle::ui {

struct EditState {
  VecX pose;
  std::vector<rig::Pin> pins;
};

class UndoStack {
 public:
  explicit UndoStack(std::size_t capacity = 200) : capacity_(capacity) {}

  // Records the state from before an edit; clears the redo side. The oldest entry goes past capacity.
  void push(EditState before);
  // The state to restore, given the current one (which goes on the other side); nullopt when empty.
  std::optional<EditState> undo(EditState current);
  std::optional<EditState> redo(EditState current);

  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  std::size_t undo_size() const { return undo_.size(); }
  void clear() { undo_.clear(); redo_.clear(); }

 private:
  std::size_t capacity_;
  std::deque<EditState> undo_, redo_;
};

}  // namespace untangle::ui
