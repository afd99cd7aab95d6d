#pragma once
// Errors at API and file boundaries.
//
// Three tiers (see DESIGN.md): bad input throws InputError; "no solution" is a status in a result
// struct; internal invariants use assert.

#include <stdexcept>
#include <string>

namespace baseplan {

/// Bad input at an API or file boundary. The message names the source (file or argument), the
/// field, what was expected and what was found, e.g.
///   "scene.yaml: trays[2].size: expected three positive numbers, got [0.4, -0.3, 0.1]".
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}

  /// Builds the standard message "<source>: <field>: expected <expected>, got <got>".
  static InputError field(const std::string& source, const std::string& field,
                          const std::string& expected, const std::string& got) {
    return InputError(source + ": " + field + ": expected " + expected + ", got " + got);
  }
};

}  // namespace baseplan
