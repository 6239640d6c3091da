#include "landmarker/core/cancel.h"

#include "landmarker/core/error.h"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace landmarker {
namespace {

std::atomic<bool> g_cancel{false};

extern "C" void OnSignal(int signal_number) {
  if (g_cancel.exchange(true)) _exit(128 + signal_number);  // second signal: stop now
}

}  // namespace

void InstallCancelHandlers() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool CancelRequested() { return g_cancel.load(std::memory_order_relaxed); }
void RequestCancel() { g_cancel = true; }
void ResetCancel() { g_cancel = false; }

void ThrowIfCancelled() {
  if (CancelRequested()) throw Error(ErrorKind::kRuntime, "interrupted by a signal; no output kept");
}

}  // namespace landmarker
