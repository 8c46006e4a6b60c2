// Policy `none`: achieves false preconditions as core does and aborts at the first failure,
// asking for human aid (the floor every campaign compares against).
#include "recovery/policy.h"

namespace mend::recovery {
namespace {

class NoneRecoveryHandler : public RecordingRecoveryHandler {
 public:
  core::RecoveryDecision Recover(core::RecoveryContext& context) override {
    RecoveryEpisode episode = StartEpisode(context);
    episode.decision = RecoveryEpisode::Decision::kAborted;
    episode.why = "policy none: abort at the first failure";
    Record(episode);
    return core::RecoveryDecision::Abort(
        core::AbortReport(context, "Policy none: no recovery attempted; human aid requested."));
  }
};

}  // namespace
}  // namespace mend::recovery

MEND_REGISTER_POLICY(kNoneRegistered,
                     {"none", "abort at the first failure, asking for human aid", 0, false,
                      [](const mend::recovery::PolicyOptions&) {
                        return std::make_unique<mend::recovery::NoneRecoveryHandler>();
                      }})
