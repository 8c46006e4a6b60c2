#include "sim/physics/joint_trajectory.h"

#include <algorithm>
#include <cmath>

namespace mend::sim {
namespace {

// peak of ds/dtau for s = 10 tau^3 - 15 tau^4 + 6 tau^5
constexpr double kPeakSpeedFactor = 1.875;

}  // namespace

JointTrajectory::JointTrajectory(std::vector<double> start, std::vector<double> end,
                                 const std::vector<double>& max_speed, double min_duration)
    : start_(std::move(start)), end_(std::move(end)), duration_(min_duration) {
  for (size_t i = 0; i < start_.size(); ++i) {
    double needed = kPeakSpeedFactor * std::abs(end_[i] - start_[i]) / max_speed[i];
    duration_ = std::max(duration_, needed);
  }
}

void JointTrajectory::Sample(double t, std::vector<double>* position,
                             std::vector<double>* velocity) const {
  double tau = duration_ > 0 ? std::clamp(t / duration_, 0.0, 1.0) : 1.0;
  double s = tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  double ds = duration_ > 0 ? 30 * tau * tau * (1 - 2 * tau + tau * tau) / duration_ : 0.0;
  position->resize(start_.size());
  velocity->resize(start_.size());
  for (size_t i = 0; i < start_.size(); ++i) {
    double delta = end_[i] - start_[i];
    (*position)[i] = start_[i] + s * delta;
    (*velocity)[i] = ds * delta;
  }
}

}  // namespace mend::sim
