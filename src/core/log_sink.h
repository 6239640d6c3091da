#pragma once
// Shared state of the stderr writers (log lines and the progress line) so they do not interleave.

#include <mutex>

namespace landmarker {

std::mutex& StderrMutex();
/// True while an unterminated terminal progress line is on screen.
bool& ProgressLineShowing();

}  // namespace landmarker
