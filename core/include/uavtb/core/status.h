// Status and StatusOr: expected failures are values, not exceptions.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace uavtb {

class Status {
 public:
  Status() = default;
  static Status Ok() { return Status(); }
  // Bad input: a scenario, MJCF, data file or argument (exit code 2).
  static Status Error(std::string message) { return Status(std::move(message), false); }
  // Something failed that the input did not cause: rendering, disk (exit code 3).
  static Status Internal(std::string message) { return Status(std::move(message), true); }

  bool ok() const { return !failed_; }
  bool internal() const { return internal_; }
  const std::string& message() const { return message_; }

 private:
  Status(std::string message, bool internal)
      : failed_(true), internal_(internal), message_(std::move(message)) {}
  bool failed_ = false;
  bool internal_ = false;
  std::string message_;
};

// A value or the Status saying why there is none.
template <class T>
class StatusOr {
 public:
  StatusOr(T value) : v_(std::move(value)) {}         // NOLINT: implicit by design
  StatusOr(Status status) : v_(std::move(status)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(v_); }
  const Status& status() const {
    static const Status kOk;
    return ok() ? kOk : std::get<Status>(v_);
  }
  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }

 private:
  std::variant<T, Status> v_;
};

// A number as a person wrote it in a message ("-1", "0.01", "1e-06"): %.6g,
// not std::to_string's "-1.000000".
std::string FormatNumber(double v);

// Formats the one message an input error gets: "file:line: key 'k': what".
std::string InputErrorMessage(const std::string& file, int line, const std::string& key,
                              const std::string& what);

}  // namespace uavtb
