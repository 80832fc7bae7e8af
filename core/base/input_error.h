// Errors in user input (scenario files, datasets, command-line arguments).
#pragma once

#include <stdexcept>
#include <string>

namespace gdch {

/// An error in user-supplied input. `location` is a JSON pointer into the scenario
/// ("/vehicles/1/gamma"), "line L, column C" for syntax errors, or empty when the
/// whole input is at fault. The command line prints "FILE: location: message" and exits 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string location, std::string message)
      : std::runtime_error(location.empty() ? message : location + ": " + message),
        location_(std::move(location)),
        message_(std::move(message)) {}

  /// Where in the input the problem is (JSON pointer or line/column); may be empty.
  const std::string& location() const { return location_; }
  /// What was expected and what was found, without the location.
  const std::string& message() const { return message_; }

 private:
  std::string location_;
  std::string message_;
};

/// A valid input that cannot be processed within the configured resources (for example a
/// game tree larger than the memory budget). The command line exits 1.
class ResourceError : public std::runtime_error {
 public:
  explicit ResourceError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace gdch
