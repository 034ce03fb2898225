// Recoverable errors inside the C++ layers: a small status value plus a message, and an
// expected-style result. Exceptions are not used for expected failures (bad files, bad input);
// the C shim turns a Status into a meo_status code and the thread-local last-error message.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace meo {

// Values mirror meo_status in include/meo/meo_common.h; they are pinned.
enum class StatusCode : int {
  kOk = 0,
  kInvalidArgument = -1,
  kIoError = -2,
  kParseError = -3,
  kUnsupported = -4,
  kOutOfRange = -5,
  kRigError = -6,
  kCancelled = -7,  // the caller asked to stop (an LLM request's cancel callback)
  kQuestion = -8,   // the translator asks the user a question (the message); nothing was changed
  kInternal = -100,
};

class Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidArgument(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
inline Status IoError(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
inline Status ParseError(std::string m) { return {StatusCode::kParseError, std::move(m)}; }
inline Status Unsupported(std::string m) { return {StatusCode::kUnsupported, std::move(m)}; }
inline Status OutOfRange(std::string m) { return {StatusCode::kOutOfRange, std::move(m)}; }
inline Status RigError(std::string m) { return {StatusCode::kRigError, std::move(m)}; }
inline Status Cancelled(std::string m) { return {StatusCode::kCancelled, std::move(m)}; }
inline Status Question(std::string m) { return {StatusCode::kQuestion, std::move(m)}; }

// Either a value or a non-ok Status. Accessing value() of an error is a programmer error.
template <typename T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}                                  // NOLINT: implicit by design
  Expected(Status status) : status_(std::move(status)) { assert(!status_.ok()); }  // NOLINT

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Status& status() const { return status_; }

  T& value() & {
    assert(ok());
    return *value_;
  }
  const T& value() const& {
    assert(ok());
    return *value_;
  }
  T&& value() && {
    assert(ok());
    return std::move(*value_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace meo
