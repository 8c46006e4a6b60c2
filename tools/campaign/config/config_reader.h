// Reading a campaign config's TOML tree: typed values, distributions and unknown keys, every
// problem collected as a ConfigError with its line and dotted key (nothing thrown).
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_CONFIG_READER_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_CONFIG_READER_H_

#include <toml++/toml.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tools/campaign/config/campaign_config.h"
#include "tools/campaign/config/distribution.h"

namespace mend::campaign {

// The values a setting may take, e.g. (0, 0.2] m for a half extent.
struct ValueRange {
  double lo = -HUGE_VAL, hi = HUGE_VAL;
  bool open_lo = false;  // lo itself excluded
  std::string what;      // "a half extent": the subject of messages ("" for none)
  std::string unit;      // "m"

  bool Contains(double v) const { return (open_lo ? v > lo : v >= lo) && v <= hi; }
  // "must be in (0, 0.2] m", "must be >= 0", "" for any finite number.
  std::string Requirement() const;
};

// The dotted key of `name` under `prefix` ("rock" + "half_x" -> "rock.half_x").
std::string JoinKey(const std::string& prefix, const std::string& name);

// The line a node starts on (0 when unknown).
int LineOf(const toml::node& node);

// "a string", "an integer", ... for messages.
std::string TypeName(const toml::node& node);

class ConfigReader {
 public:
  ConfigReader(std::string file, std::vector<ConfigError>* errors,
               std::map<std::string, int>* key_lines)
      : file_(std::move(file)), errors_(errors), key_lines_(key_lines) {}

  // Reports `message` about `key` at `at` (a line alone: column 0), at a node, or at a line.
  void Error(toml::source_position at, const std::string& key, const std::string& message);
  void Error(const toml::node& at, const std::string& key, const std::string& message) {
    Error(at.source().begin, key, message);
  }
  void Error(int line, const std::string& key, const std::string& message) {
    Error(toml::source_position{static_cast<toml::source_index>(line), 0}, key, message);
  }
  int reported() const { return static_cast<int>(columns_.size()); }  // errors so far
  // Puts the errors reported so far in file order: by line, then column.
  void SortByPosition();

  void Record(const std::string& key, const toml::node& node);

  // Reports each key of `table` not in `allowed` ("unknown key; did you mean 'x'?"); `what`
  // names the table in the hint when no key is near ("[rock]").
  void CheckKeys(const toml::table& table, const std::string& prefix,
                 const std::vector<std::string>& allowed, const std::string& what);

  // Typed values of `table[name]`: nullopt when absent (nothing reported) or wrong (reported).
  std::optional<int64_t> Integer(const toml::table& table, const std::string& prefix,
                                 const std::string& name, int64_t lo, int64_t hi);
  std::optional<double> Number(const toml::table& table, const std::string& prefix,
                               const std::string& name, const ValueRange& range);
  std::optional<std::string> String(const toml::table& table, const std::string& prefix,
                                    const std::string& name);
  std::optional<Distribution> Dist(const toml::table& table, const std::string& prefix,
                                   const std::string& name, const ValueRange& range);

  // A node as a finite number within `range`, named `key` in messages.
  std::optional<double> NumberOf(const toml::node& node, const std::string& key,
                                 const ValueRange& range);
  // A node as a distribution: a number (fixed) or a table (see campaign_config.h), its draws
  // within `range`.
  std::optional<Distribution> DistributionOf(const toml::node& node, const std::string& key,
                                             const ValueRange& range);
  // A table of the given names to numbers, or an array of exactly names.size() numbers; names
  // not given are 0.
  std::optional<std::vector<double>> NamedNumbers(const toml::node& node, const std::string& key,
                                                  const std::vector<std::string>& names,
                                                  const ValueRange& range);

 private:
  std::optional<Distribution> DistributionTable(const toml::table& table, const std::string& key,
                                                bool component);
  std::optional<Distribution> Mixture(const toml::node& node, const std::string& key);
  std::optional<std::pair<double, double>> Pair(const toml::node& node, const std::string& key,
                                                const char* form);
  void CheckRange(const Distribution& d, const toml::node& node, const std::string& key,
                  const ValueRange& range);

  std::string file_;
  std::vector<ConfigError>* errors_;
  std::map<std::string, int>* key_lines_;
  std::vector<int> columns_;  // of the errors this reader reported, in order
};

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_CONFIG_READER_H_
