#include "tools/campaign/runner/indexed_runner.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "core/number_text.h"

namespace mend::campaign {

int HardwareThreads() {
  if (const char* text = std::getenv("MEND_HARDWARE_THREADS")) {
    const core::Converted<std::int64_t> value = core::ToInteger(text, 1, 4096);
    if (value.ok()) return static_cast<int>(*value.value);
  }
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware == 0 ? 1 : static_cast<int>(hardware);
}

int MaxJobs() {
  return 2 * HardwareThreads();
}

int ClampJobs(int requested, int items) {
  int jobs = requested > 0 ? requested : HardwareThreads();
  jobs = std::min({std::max(jobs, 1), MaxJobs(), std::max(items, 1)});
  return jobs;
}

void RunIndexed(int count, int jobs, const std::function<void(int index)>& work,
                const std::atomic<bool>* stop) {
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::atomic<bool> failed{false};
  auto worker = [&] {
    while (!failed && !(stop && *stop)) {
      const int i = next++;
      if (i >= count) return;
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  if (jobs <= 1) {
    worker();
  } else {
    std::vector<std::thread> threads;
    for (int j = 0; j < jobs; ++j) threads.emplace_back(worker);
    for (std::thread& thread : threads) thread.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace mend::campaign
