#pragma once
// Status and StatusOr: how bad input and numerical failure travel up to the user.
// The message is a sentence a user can act on ("pose.glb: node 'Hips' has a NaN rotation").
#include <optional>
#include <string>
#include <utility>

namespace untangle {

enum class StatusCode {
  kOk = 0,
  kInvalidInput,  // the user's file or arguments are wrong
  kNotFound,      // a file or name does not exist
  kIoError,       // reading or writing failed
  kSolverFailed,  // the solver ran but did not reach its goal
  kInternal,      // a bug: should not happen
};

class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok() { return Status(); }
  bool is_ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status invalid_input(std::string message) {
  return Status(StatusCode::kInvalidInput, std::move(message));
}
inline Status io_error(std::string message) { return Status(StatusCode::kIoError, std::move(message)); }

// A value or the reason there is none.
template <typename T>
class StatusOr {
 public:
  StatusOr(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  StatusOr(Status status) : status_(std::move(status)) {}  // NOLINT: implicit by design

  bool is_ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  const T& operator*() const { return *value_; }
  T& operator*() { return *value_; }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace untangle
