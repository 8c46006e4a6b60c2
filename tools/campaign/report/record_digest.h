// What the campaign report reads of results.jsonl, gathered one record at a time, so that the
// report of a campaign of any size holds no more than a few numbers per policy and a caption
// per explanation kind (ReportInputs::records, tools/campaign/report/report.h).
#ifndef MEND_TOOLS_CAMPAIGN_REPORT_RECORD_DIGEST_H_
#define MEND_TOOLS_CAMPAIGN_REPORT_RECORD_DIGEST_H_

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace mend::campaign {

// The count of records, each policy's info actions and the first failure of each explanation
// kind, of the records added in file order. Reads them tolerantly
// (tools/campaign/report/report_json.h): never throws on a record's shape.
class RecordDigest {
 public:
  // The mean of the info_actions of one policy's records that have a number there.
  struct Mean {
    double sum = 0, count = 0;
  };

  // Adds the next record of results.jsonl.
  void Add(const nlohmann::json& record);

  // How many records were added.
  std::size_t records() const { return records_; }

  // The info actions of the records whose "policy" is `policy` (count 0: none).
  Mean InfoActions(const std::string& policy) const;

  // "trial 4, policy mend, MOVE-HAND-TO-GRASP: the rock slipped": the first record's failure
  // whose explanation is of `kind`, or "" when none is.
  std::string Caption(const std::string& kind) const;

 private:
  std::size_t records_ = 0;
  std::map<std::string, Mean> info_actions_;     // by policy
  std::map<std::string, std::string> captions_;  // by explanation kind
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_REPORT_RECORD_DIGEST_H_
