#pragma once
/// @file
/// The one worker pool of agpush: every parallel loop (CV fits, trees of a
/// forest, feature tables, the generator's samples) is a ParallelFor on it.
///
/// The pool is process-wide and holds (largest `jobs` asked for) − 1 threads;
/// the thread that calls ParallelFor always works on its own loop, and idle
/// pool threads join loops that have work left, up to each loop's `jobs`. So
/// a loop nested inside another (the trees of a forest inside a CV fold) gets
/// only the threads the outer loop leaves idle: with the same `jobs`
/// everywhere, no more than `jobs` threads ever run, and no loop can
/// deadlock waiting for a busy pool.
///
/// Determinism is the caller's: tasks write only their own output slot and
/// draw from seeds derived from their index, so a result never depends on
/// which thread ran which index.

#include <cstdint>
#include <functional>

namespace agpush::base {

/// The worker count for `jobs` (0 = hardware threads), clamped to [1, tasks].
int ResolveJobs(int jobs, std::int64_t tasks);

/// Runs task(i) for i in [0, n) on at most ResolveJobs(jobs, n) threads, the
/// calling thread among them, each index exactly once, claimed in increasing
/// order (a task may therefore wait for a lower index to finish: that index
/// is already running). Returns when every claimed task has finished. If any
/// task throws, no further index is started and the exception of the lowest
/// failing index is rethrown.
void ParallelFor(std::int64_t n, int jobs, const std::function<void(std::int64_t)>& task);

/// As ParallelFor, but task(i, worker) also gets the worker's slot in
/// [0, ResolveJobs(jobs, n)): one thread holds a slot for the whole loop, so
/// per-slot resources (a renderer, scratch buffers) are never shared between
/// threads. Slot 0 is the calling thread.
void ParallelForWorkers(std::int64_t n, int jobs, const std::function<void(std::int64_t index, int worker)>& task);

/// The threads the shared pool has started so far (for tests and logs).
int WorkerPoolThreads();

}  // namespace agpush::base
