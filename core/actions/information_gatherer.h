// How recovery runs information-gathering primitives (TOUCH-TEST, BUMP-TESTs: thesis 5.2.3):
// through the executive, which enters ACQUIRE, sends the primitive, records the reply in the
// trace and updates the hand in the world model.
#ifndef MEND_CORE_ACTIONS_INFORMATION_GATHERER_H_
#define MEND_CORE_ACTIONS_INFORMATION_GATHERER_H_

#include "core/actions/primitive.h"

namespace mend::core {

class InformationGatherer {
 public:
  virtual ~InformationGatherer() = default;

  // Executes `primitive` in the ACQUIRE state and returns the operative module's reply.
  virtual PrimitiveReply Acquire(const Primitive& primitive) = 0;
};

}  // namespace mend::core

#endif  // MEND_CORE_ACTIONS_INFORMATION_GATHERER_H_
