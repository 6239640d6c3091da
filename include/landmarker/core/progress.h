#pragma once
// Progress of long operations on stderr: one updating line on a terminal, plain periodic lines
// otherwise, JSON-lines events in "json" mode, nothing in "none" mode. Add() is thread-safe and
// cheap enough to call per item from parallel loops.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace landmarker {

enum class ProgressMode { kAuto, kTerminal, kPlain, kJson, kNone };

/// Chooses how every Progress renders; kAuto picks kTerminal when stderr is a TTY, else kPlain.
void SetProgressMode(ProgressMode mode);
ProgressMode GetProgressMode();
/// Parses "auto|tty|plain|json|none"; throws a usage error otherwise.
ProgressMode ParseProgressMode(const std::string& text);

class Progress {
 public:
  /// `total` = 0 means unknown (the line shows a count instead of a percentage).
  Progress(std::string label, std::uint64_t total);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void Add(std::uint64_t n = 1);
  /// Prints the final line (called by the destructor if not called before).
  void Finish();

 private:
  void MaybeRender(bool force);

  std::string label_;
  std::uint64_t total_;
  std::atomic<std::uint64_t> done_{0};
  std::atomic<bool> finished_{false};
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_render_;
  std::mutex render_mutex_;
  ProgressMode mode_;
};

}  // namespace landmarker
