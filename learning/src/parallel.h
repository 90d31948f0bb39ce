#pragma once
// A minimal fork-join loop for independent, separately seeded tasks.

#include <functional>

namespace agpush::learning::internal {

/// The worker count for `jobs` (0 = hardware threads) and `tasks` tasks.
int ResolveJobs(int jobs, int tasks);

/// Runs task(0) .. task(n - 1) on `jobs` threads (jobs >= 1; 1 runs them in
/// the calling thread), each index exactly once, in no particular order.
/// Tasks must write only their own slot of the output. If any task throws,
/// the exception of the lowest failing index is rethrown after all workers
/// have stopped (tasks not yet started are skipped).
void ParallelFor(int n, int jobs, const std::function<void(int)>& task);

}  // namespace agpush::learning::internal
