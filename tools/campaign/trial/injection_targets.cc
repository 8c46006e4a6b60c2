#include "tools/campaign/trial/injection_targets.h"

#include "core/actions/action_library.h"
#include "core/diagnostic.h"
#include "core/suggest.h"

namespace mend::campaign {

std::vector<ConfigError> CheckInjectionTargets(const CampaignConfig& config) {
  const core::ActionLibrary library = core::ActionLibrary::Jpl();
  std::vector<std::string> movers;  // the actions that send MOVETOs
  for (const std::string& name : library.Names()) {
    if (library.Find(name)->MaxMoves() > 0) movers.push_back(name);
  }
  std::string listed;
  for (const std::string& name : movers) listed += (listed.empty() ? "" : ", ") + name;
  std::vector<ConfigError> errors;
  for (std::size_t i = 0; i < config.injections.size(); ++i) {
    const ServoInjection& injection = config.injections[i];
    if (injection.action.empty()) continue;  // a world variant: it moves nothing
    const std::string prefix = "servo.injection[" + std::to_string(i) + "]";
    const auto line = [&](const std::string& key) {
      auto it = config.key_lines.find(prefix + "." + key);
      return it != config.key_lines.end() ? it->second : injection.line;
    };
    const core::ActionRoutines* action = library.Find(injection.action);
    if (action == nullptr || action->MaxMoves() == 0) {
      const std::string what = action == nullptr
                                   ? "no action " + core::QuoteInput(injection.action) +
                                         core::DidYouMean(injection.action, movers)
                                   : injection.action + " sends no MOVETO";
      errors.push_back({config.path, line("action"), prefix + ".action",
                        what + "; a servo error hits an action that moves the arm: " + listed});
      continue;
    }
    if (injection.motion >= action->MaxMoves()) {
      const int most = action->MaxMoves();
      errors.push_back({config.path, line("motion"), prefix + ".motion",
                        injection.action + " sends at most " + std::to_string(most) + " MOVETO" +
                            (most == 1 ? "" : "s") + " (motion 0" +
                            (most == 1 ? "" : " to " + std::to_string(most - 1)) + "), not " +
                            std::to_string(injection.motion)});
    }
  }
  return errors;
}

}  // namespace mend::campaign
