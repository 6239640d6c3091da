#pragma once
// Cooperative cancellation: SIGINT/SIGTERM set a flag that long loops poll, so a run stops by
// throwing (and unwinding: temporary files are removed) instead of dying with partial output.

namespace landmarker {

/// Installs SIGINT/SIGTERM handlers that request cancellation (a second signal exits at once).
void InstallCancelHandlers();
bool CancelRequested();
void RequestCancel();
/// Clears a request (for embedders that run several jobs in one process, and for tests).
void ResetCancel();
/// Throws Error(kRuntime, "interrupted") when a cancel was requested.
void ThrowIfCancelled();

}  // namespace landmarker
