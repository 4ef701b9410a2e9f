#pragma once

#include <string>
#include <utility>
#include <variant>

namespace cicerone {

/// What went wrong, in words a user can act on (name the file and the place).
struct Error {
  std::string message;
};

/// A value or an Error: the std::expected-style return type for anything that can fail on input.
template <typename T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}  // NOLINT

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

/// For functions that return nothing but can fail.
struct Ok {};
using Status = Result<Ok>;

}  // namespace cicerone
