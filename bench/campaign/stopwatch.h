// Elapsed wall time and the process's CPU time (all its threads) together: on a machine that
// others load, CPU time still says what the work cost.
#ifndef MEND_BENCH_CAMPAIGN_STOPWATCH_H_
#define MEND_BENCH_CAMPAIGN_STOPWATCH_H_

#include <time.h>

namespace mend::bench {

struct Elapsed {
  double wall_s = 0;
  double cpu_s = 0;
  Elapsed& operator+=(const Elapsed& other) {
    wall_s += other.wall_s;
    cpu_s += other.cpu_s;
    return *this;
  }
};

// Started when made; Read() gives the time since.
class Stopwatch {
 public:
  Stopwatch() : wall_(Now(CLOCK_MONOTONIC)), cpu_(Now(CLOCK_PROCESS_CPUTIME_ID)) {}
  Elapsed Read() const {
    return {Now(CLOCK_MONOTONIC) - wall_, Now(CLOCK_PROCESS_CPUTIME_ID) - cpu_};
  }

 private:
  static double Now(clockid_t clock) {
    timespec t;
    clock_gettime(clock, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
  }
  double wall_, cpu_;
};

}  // namespace mend::bench

#endif  // MEND_BENCH_CAMPAIGN_STOPWATCH_H_
