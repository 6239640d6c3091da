#pragma once
// The library's one exception type. Its kind tells the CLI which exit code to use:
// bad input, usage and configuration -> 2; I/O and runtime failures -> 1.

#include <stdexcept>
#include <string>
#include <string_view>

namespace landmarker {

enum class ErrorKind {
  kInput,    ///< a file or value given by the user is wrong or unreadable
  kUsage,    ///< command-line misuse
  kConfig,   ///< a configuration key or value is wrong
  kIo,       ///< writing output failed (disk full, not writable)
  kRuntime,  ///< anything else that stops a run (interrupted, internal limits)
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }
  /// 2 for input/usage/config errors, 1 for I/O and runtime failures.
  int exit_code() const {
    return kind_ == ErrorKind::kIo || kind_ == ErrorKind::kRuntime ? 1 : 2;
  }

 private:
  ErrorKind kind_;
};

/// "FILE: PROBLEM" as an input error, the form every reader uses.
Error InputError(std::string_view file, std::string_view problem);
/// "FILE: PROBLEM" as an output (I/O) error.
Error IoError(std::string_view file, std::string_view problem);
Error ConfigError(std::string_view message);
Error UsageError(std::string_view message);

}  // namespace landmarker
