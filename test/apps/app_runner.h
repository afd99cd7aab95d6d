#pragma once
// Runs a command-line tool and captures its exit code, stdout and stderr.

#include <string>

namespace baseplan::test {

struct AppRun {
  int exit_code = -1;
  std::string out;  ///< standard output
  std::string err;  ///< standard error
  /// The last non-empty line of standard output (the tools' JSON summary line).
  std::string lastLine() const;
};

/// Runs `command` through /bin/sh (the caller quotes its arguments).
AppRun runApp(const std::string& command);

/// Quotes one shell argument.
std::string shellQuote(const std::string& arg);

}  // namespace baseplan::test
