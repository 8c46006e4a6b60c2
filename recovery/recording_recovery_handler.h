// A recovery handler that keeps a RecoveryEpisode for every failure it handled, so a trial's
// record, the scenario output and the pictures can show what recovery thought and did.
#ifndef MEND_RECOVERY_RECORDING_RECOVERY_HANDLER_H_
#define MEND_RECOVERY_RECORDING_RECOVERY_HANDLER_H_

#include <vector>

#include "core/exec/recovery_handler.h"
#include "recovery/recovery_episode.h"

namespace mend::recovery {

class RecordingRecoveryHandler : public core::RecoveryHandler {
 public:
  // The episodes since construction or the last Reset, in order of the failures.
  const std::vector<RecoveryEpisode>& episodes() const { return episodes_; }

  // Starts a new trial: forgets the episodes (and, in subclasses, restores any budget).
  virtual void Reset() { episodes_.clear(); }

 protected:
  // A new episode for the failure of `context`: its node, label, action and failure filled in.
  static RecoveryEpisode StartEpisode(const core::RecoveryContext& context) {
    RecoveryEpisode episode;
    episode.failed_node = context.failed_node;
    if (const core::TraceNode* node = context.trace.Find(context.failed_node)) {
      episode.failed_label = node->label;
      episode.failed_action = core::ToString(node->call);
    }
    episode.failure = core::ToString(context.failure);
    return episode;
  }

  // Keeps `episode`.
  void Record(RecoveryEpisode episode) { episodes_.push_back(std::move(episode)); }

 private:
  std::vector<RecoveryEpisode> episodes_;
};

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_RECORDING_RECOVERY_HANDLER_H_
