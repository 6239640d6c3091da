#include "landmarker/core/log.h"

#include "log_sink.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace landmarker {
namespace {

std::atomic<LogLevel> g_level{LogLevel::kInfo};

const char* Prefix(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug: ";
    case LogLevel::kInfo: return "";
    case LogLevel::kWarn: return "warning: ";
    case LogLevel::kError: return "error: ";
    case LogLevel::kSilent: return "";
  }
  return "";
}

}  // namespace

std::mutex& StderrMutex() {
  static std::mutex mutex;
  return mutex;
}

bool& ProgressLineShowing() {
  static bool showing = false;
  return showing;
}

void SetLogLevel(LogLevel level) { g_level = level; }
LogLevel GetLogLevel() { return g_level; }

void LogLine(LogLevel level, std::string_view message) {
  if (level < g_level.load()) return;
  std::lock_guard<std::mutex> lock(StderrMutex());
  if (ProgressLineShowing()) {
    std::fputs("\r\033[K", stderr);  // erase the progress line; it is redrawn on the next update
    ProgressLineShowing() = false;
  }
  std::fprintf(stderr, "%s%.*s\n", Prefix(level), static_cast<int>(message.size()), message.data());
  std::fflush(stderr);
}

}  // namespace landmarker
