// A thread's spare mjData, reused by the next World, EYE belief or kinematics scratch of a model
// with the same sizes: a campaign trial then neither allocates nor faults in the ~20 MB of a
// fresh mjData (its 4.7 MB buffer and 15 MB stack for the shipped scenes) each time.
#ifndef MEND_SIM_PHYSICS_DATA_POOL_H_
#define MEND_SIM_PHYSICS_DATA_POOL_H_

#include <memory>
#include <string>

struct mjModel_;
typedef struct mjModel_ mjModel;
struct mjData_;
typedef struct mjData_ mjData;

namespace mend::sim {

// Gives an mjData back to the pool of the thread that drops it (or deletes it when that pool
// is full). `sizes` says which models it fits.
struct PooledDataReleaser {
  std::string sizes;
  void operator()(mjData* data) const;
};
using PooledData = std::unique_ptr<mjData, PooledDataReleaser>;

// An mjData for `model` in the state mj_makeData gives: a spare one of this thread whose model
// had the same sizes, reset by mj_resetData (which rewrites its whole buffer and header), or a
// new one. Only the stack's contents can differ from a new mjData's, and MuJoCo writes every
// stack array before reading it (tests/sim/data_pool_test.cc runs trials on a stack of NaNs).
PooledData MakePooledData(const mjModel* model);

// An mjData for `model` as its last user left it (or new): for the kinematics alone, whose
// inputs ResetKinematicInputs sets as a reset does, without rewriting the other 4.7 MB.
PooledData TakePooledData(const mjModel* model);

// Sets what mj_kinematics reads (qpos, mocap_pos, mocap_quat) as mj_resetData does: qpos0 and
// the mocap bodies' places. mj_kinematics, mj_comPos, mj_camlight and the Jacobians then give
// what they give on a reset mjData.
void ResetKinematicInputs(const mjModel* model, mjData* data);

// How many spare mjData this thread's pool holds.
int PooledDataCount();

}  // namespace mend::sim

#endif  // MEND_SIM_PHYSICS_DATA_POOL_H_
