#include "tools/campaign/indexed_runner.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mend::campaign {

int MaxJobs() {
  const unsigned hardware = std::thread::hardware_concurrency();
  return 2 * static_cast<int>(hardware == 0 ? 1 : hardware);
}

int ClampJobs(int requested, int items) {
  int jobs = requested > 0 ? requested : static_cast<int>(std::thread::hardware_concurrency());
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
