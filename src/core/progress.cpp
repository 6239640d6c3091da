#include "landmarker/core/progress.h"

#include "landmarker/core/error.h"
#include "landmarker/core/log.h"
#include "log_sink.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace landmarker {
namespace {

std::atomic<ProgressMode> g_mode{ProgressMode::kAuto};

ProgressMode Resolve(ProgressMode mode) {
  if (mode != ProgressMode::kAuto) return mode;
  return isatty(STDERR_FILENO) ? ProgressMode::kTerminal : ProgressMode::kPlain;
}

double Seconds(std::chrono::steady_clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Plain lines are rarer than terminal redraws so that CI logs stay short.
constexpr double kTerminalPeriodS = 0.1;
constexpr double kPlainPeriodS = 5.0;

}  // namespace

void SetProgressMode(ProgressMode mode) { g_mode = mode; }
ProgressMode GetProgressMode() { return g_mode; }

ProgressMode ParseProgressMode(const std::string& text) {
  if (text == "auto") return ProgressMode::kAuto;
  if (text == "tty") return ProgressMode::kTerminal;
  if (text == "plain") return ProgressMode::kPlain;
  if (text == "json") return ProgressMode::kJson;
  if (text == "none") return ProgressMode::kNone;
  throw UsageError(fmt::format("--progress must be auto, tty, plain, json or none, got '{}'", text));
}

Progress::Progress(std::string label, std::uint64_t total)
    : label_(std::move(label)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_render_(start_),
      mode_(Resolve(g_mode.load())) {
  if (GetLogLevel() > LogLevel::kInfo) mode_ = ProgressMode::kNone;
}

Progress::~Progress() { Finish(); }

void Progress::Add(std::uint64_t n) {
  done_.fetch_add(n, std::memory_order_relaxed);
  if (mode_ != ProgressMode::kNone) MaybeRender(false);
}

void Progress::Finish() {
  if (finished_.exchange(true)) return;
  if (mode_ != ProgressMode::kNone) MaybeRender(true);
}

void Progress::MaybeRender(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const double period = mode_ == ProgressMode::kTerminal ? kTerminalPeriodS : kPlainPeriodS;
  std::unique_lock<std::mutex> lock(render_mutex_, std::defer_lock);
  if (force) {
    lock.lock();
  } else {
    if (!lock.try_lock()) return;  // another thread is rendering; skip this update
    if (Seconds(now - last_render_) < period) return;
  }
  last_render_ = now;
  const std::uint64_t done = done_.load(std::memory_order_relaxed);
  const double elapsed = Seconds(now - start_);
  std::string amount =
      total_ > 0 ? fmt::format("{:3.0f}% ({}/{})", 100.0 * double(done) / double(total_), done, total_)
                 : fmt::format("{}", done);
  std::lock_guard<std::mutex> out(StderrMutex());
  switch (mode_) {
    case ProgressMode::kTerminal:
      std::fprintf(stderr, "\r\033[K%s %s %.1fs%s", label_.c_str(), amount.c_str(), elapsed,
                   force ? "\n" : "");
      ProgressLineShowing() = !force;
      break;
    case ProgressMode::kPlain:
      std::fprintf(stderr, "%s %s %.1fs%s\n", label_.c_str(), amount.c_str(), elapsed,
                   force ? " done" : "");
      break;
    case ProgressMode::kJson:
      std::fprintf(stderr,
                   "{\"event\":\"progress\",\"stage\":\"%s\",\"done\":%llu,\"total\":%llu,"
                   "\"elapsed_s\":%.3f,\"finished\":%s}\n",
                   label_.c_str(), static_cast<unsigned long long>(done),
                   static_cast<unsigned long long>(total_), elapsed, force ? "true" : "false");
      break;
    default:
      break;
  }
  std::fflush(stderr);
}

}  // namespace landmarker
