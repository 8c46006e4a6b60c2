// Writes an outcome model back as the text ParseOutcomeModels reads (the format of
// core/knowledge/outcomes/move_hand_to_grasp.kb), for models made by a program (`mend learn`).
#ifndef MEND_RECOVERY_OUTCOME_MODEL_WRITER_H_
#define MEND_RECOVERY_OUTCOME_MODEL_WRITER_H_

#include <string>
#include <vector>

#include "recovery/outcome_model.h"

namespace mend::recovery {

// What to write beside the model: `header` lines before it and, for test i of the model (file
// order), `test_comments[i]` lines just above its row (each written as "; line"; missing or
// empty: none).
struct OutcomeModelNotes {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> test_comments;
  std::vector<std::string> frequencies;        // above the FREQUENCIES clause
  std::vector<std::string> anomaly_threshold;  // above the ANOMALY-THRESHOLD(S) clause
};

// `model` as an OUTCOME-MODEL form: ACTION, APPLIES-TO (when it has reasons), OUTCOMES, the
// tests in order (FEEDBACK, or ACQUIRE with its cost), the ACQUIRE-WHEN rules in order, one
// RECOVERY per outcome (NULL-PLAN when it has no steps, or HUMAN-AID); a learned model's
// READINGS after each test's row, then its FREQUENCIES and ANOMALY-THRESHOLD(S). Parsing the text
// gives back the same model, apart from source locations.
std::string OutcomeModelText(const OutcomeModel& model, const OutcomeModelNotes& notes = {});

}  // namespace mend::recovery

#endif  // MEND_RECOVERY_OUTCOME_MODEL_WRITER_H_
