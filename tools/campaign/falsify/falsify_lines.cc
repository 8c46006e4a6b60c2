#include "tools/campaign/falsify/falsify_lines.h"

namespace mend::campaign {

using nlohmann::json;

std::string SearchLineProblem(const json& line) {
  if (!line.is_object() || !line.contains("trial") || !line["trial"].is_number_integer() ||
      !line.contains("iteration") || !line["iteration"].is_number_integer()) {
    return "not the search's line (it needs an integer trial and iteration)";
  }
  const bool shaped = line.contains("latent") && line["latent"].is_object() &&
                      line.contains("objective") && line["objective"].is_number() &&
                      line.contains("score") && line["score"].is_number() &&
                      line.contains("counterexample") && line["counterexample"].is_boolean() &&
                      line.contains("constraint") && line["constraint"].is_boolean() &&
                      line.contains("record") && line["record"].is_object();
  if (!shaped) {
    return "not a trial of the search (it needs latent, score, objective, counterexample, "
           "constraint and record)";
  }
  return "";
}

bool SameWorld(const json& line, const Latent& z, const LatentSpace& space) {
  std::string error;
  const std::optional<Latent> found = LatentFromJson(space, line.at("latent"), &error);
  return found && *found == z;
}

std::string LinesText(const std::vector<json>& lines) {
  std::string text;
  for (const json& line : lines) text += line.dump() + "\n";
  return text;
}

}  // namespace mend::campaign
