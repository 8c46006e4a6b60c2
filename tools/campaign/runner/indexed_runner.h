// The indexed parallel runner shared by campaigns, outcome discovery and eye evaluation:
// items 0..count-1 handed to worker threads in index order. What a worker does with item i
// must depend on i only (each worker owns its World and GL context), so results do not depend
// on the number of workers or the order they finish.
#ifndef MEND_TOOLS_CAMPAIGN_RUNNER_INDEXED_RUNNER_H_
#define MEND_TOOLS_CAMPAIGN_RUNNER_INDEXED_RUNNER_H_

#include <atomic>
#include <functional>

namespace mend::campaign {

// The machine's hardware threads (at least 1), or $MEND_HARDWARE_THREADS when it is set to a
// number in 1..4096: a test can stand for a bigger machine (the determinism test runs 8
// workers on 2 cores this way).
int HardwareThreads();

// The most worker threads worth starting: twice the hardware threads.
int MaxJobs();

// `requested` workers (0: the hardware thread count), at least 1, at most MaxJobs() and at
// most `items`.
int ClampJobs(int requested, int items);

// Runs `work(i)` for i = 0..count-1 on `jobs` threads (jobs <= 1: on this thread). Once `stop`
// (may be null) is set no new item starts; running ones finish. An exception escaping `work`
// is a broken invariant: it is rethrown here after every worker has stopped.
void RunIndexed(int count, int jobs, const std::function<void(int index)>& work,
                const std::atomic<bool>* stop = nullptr);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_RUNNER_INDEXED_RUNNER_H_
