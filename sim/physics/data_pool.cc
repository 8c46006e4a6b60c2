#include "sim/physics/data_pool.h"

#include <mujoco/mujoco.h>

#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace mend::sim {
namespace {

// More than a trial holds at once (the World's, the belief's, the kinematics', a scratch and
// a snapshot), so that a campaign worker allocates none after its first trials.
constexpr std::size_t kMaxSpare = 8;

// mjModel's size fields (nq .. nbuffer): they alone fix an mjData's layout.
std::string SizesOf(const mjModel* model) {
  return std::string(reinterpret_cast<const char*>(model), offsetof(mjModel, opt));
}

// Set once this thread's pool is destroyed: an mjData dropped later (by a thread_local or
// static owner destroyed after it) is deleted instead.
thread_local bool pool_gone = false;

// This thread's spare mjData with their models' sizes; deleted when the thread ends.
class Pool {
 public:
  ~Pool() {
    for (auto& [sizes, data] : spare_) mj_deleteData(data);
    pool_gone = true;
  }
  // The spare mjData of `sizes` given back last (its memory the likeliest in cache), or null.
  mjData* Take(const std::string& sizes) {
    for (auto it = spare_.rbegin(); it != spare_.rend(); ++it) {
      if (it->first != sizes) continue;
      mjData* data = it->second;
      spare_.erase(std::next(it).base());
      return data;
    }
    return nullptr;
  }
  void Keep(const std::string& sizes, mjData* data) {
    if (spare_.size() >= kMaxSpare) {
      mj_deleteData(data);
      return;
    }
    spare_.emplace_back(sizes, data);
  }
  int size() const { return static_cast<int>(spare_.size()); }

 private:
  std::vector<std::pair<std::string, mjData*>> spare_;
};

Pool& ThreadPool() {
  thread_local Pool pool;
  return pool;
}

}  // namespace

void PooledDataReleaser::operator()(mjData* data) const {
  if (data == nullptr) return;
  if (pool_gone) {
    mj_deleteData(data);
  } else {
    ThreadPool().Keep(sizes, data);
  }
}

PooledData TakePooledData(const mjModel* model) {
  std::string sizes = SizesOf(model);
  mjData* data = pool_gone ? nullptr : ThreadPool().Take(sizes);
  if (data == nullptr) data = mj_makeData(model);
  return PooledData(data, PooledDataReleaser{std::move(sizes)});
}

PooledData MakePooledData(const mjModel* model) {
  PooledData data = TakePooledData(model);
  mj_resetData(model, data.get());  // a new one's second reset: the same state
  return data;
}

void ResetKinematicInputs(const mjModel* model, mjData* data) {
  mju_copy(data->qpos, model->qpos0, model->nq);
  for (int body = 0; body < model->nbody; ++body) {
    const int mocap = model->body_mocapid[body];
    if (mocap < 0) continue;
    mju_copy3(data->mocap_pos + 3 * mocap, model->body_pos + 3 * body);
    mju_copy4(data->mocap_quat + 4 * mocap, model->body_quat + 4 * body);
  }
}

int PooledDataCount() {
  return pool_gone ? 0 : ThreadPool().size();
}

}  // namespace mend::sim
