// Limits on a campaign config's TOML that toml++ does not enforce itself: how deep dotted keys
// and table headers nest (toml++ builds and destroys nested tables recursively: 200,000 levels
// overflow the stack) and how many tables a file opens (it checks each header against those
// before: quadratic time).
#ifndef MEND_TOOLS_CAMPAIGN_CONFIG_TOML_SHAPE_H_
#define MEND_TOOLS_CAMPAIGN_CONFIG_TOML_SHAPE_H_

#include <optional>
#include <string>
#include <string_view>

namespace mend::campaign {

// How many dotted-key levels one line of a config may open.
inline constexpr int kMaxTomlKeyDepth = 64;
// How many table headers ([x] or [[x]]) a config may have.
inline constexpr int kMaxTomlTables = 1024;

// What is wrong with the shape of TOML `text`, and on which line.
struct TomlShapeError {
  int line = 0;
  std::string message;
};

// The first line of `text` (normalised, see core/text_file.h) whose keys nest more than
// kMaxTomlKeyDepth deep, or the header past kMaxTomlTables; nothing when within the limits.
// Strings and comments are skipped; a dot inside a number such as 0.25 is not a key level.
std::optional<TomlShapeError> CheckTomlShape(std::string_view text);

}  // namespace mend::campaign

#endif  // MEND_TOOLS_CAMPAIGN_CONFIG_TOML_SHAPE_H_
