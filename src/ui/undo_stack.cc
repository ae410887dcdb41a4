#include "ui/undo_stack.h"

#include <utility>

namespace untangle::ui {

void UndoStack::push(EditState before) {
  undo_.push_back(std::move(before));
  while (undo_.size() > capacity_) undo_.pop_front();
  redo_.clear();
}

std::optional<EditState> UndoStack::undo(EditState current) {
  if (undo_.empty()) return std::nullopt;
  EditState out = std::move(undo_.back());
  undo_.pop_back();
  redo_.push_back(std::move(current));
  return out;
}

std::optional<EditState> UndoStack::redo(EditState current) {
  if (redo_.empty()) return std::nullopt;
  EditState out = std::move(redo_.back());
  redo_.pop_back();
  undo_.push_back(std::move(current));
  while (undo_.size() > capacity_) undo_.pop_front();
  return out;
}

}  // namespace untangle::ui
