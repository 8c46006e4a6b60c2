// CanonicalToml: every setting in a fixed order, numbers in their shortest exact form, so that
// parsing the text gives the config back and equal configs give equal text.
#include "tools/campaign/config/canonical_toml.h"

#include <cstdio>
#include <sstream>

#include "tools/campaign/config/config_reader.h"
#include "tools/campaign/config/config_schema.h"

namespace mend::campaign {
namespace {

constexpr double kNoClip = 1e300;

// A TOML float: the shortest exact text, with ".0" where it would read as an integer.
std::string Float(double v) {
  std::string text = ExactNumber(v);
  if (text.find_first_of(".eni") == std::string::npos) text += ".0";
  return text;
}

std::string Quote(const std::string& s) {
  std::string text = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      text += '\\';
      text += ch;
    } else if (c < 0x20 || c == 0x7f) {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\u%04X", c);
      text += escape;
    } else {
      text += ch;
    }
  }
  return text + "\"";
}

std::string Pair(double a, double b) {
  return "[" + Float(a) + ", " + Float(b) + "]";
}

// The keys of a distribution that is not a mixture, without braces: "uniform = [a, b]".
std::string Form(const Distribution& d) {
  switch (d.kind) {
    case Distribution::Kind::kFixed:
      return "fixed = " + Float(d.value);
    case Distribution::Kind::kUniform:
      return "uniform = " + Pair(d.min, d.max);
    case Distribution::Kind::kNormal: {
      std::string text = "normal = " + Pair(d.mean, d.sigma);
      if (d.lo > -kNoClip || d.hi < kNoClip) text += ", clip = " + Pair(d.lo, d.hi);
      return text;
    }
    case Distribution::Kind::kMixture:
      break;
  }
  return "";
}

std::string DistributionToml(const Distribution& d) {
  if (d.kind == Distribution::Kind::kFixed) return Float(d.value);
  if (d.kind != Distribution::Kind::kMixture) return "{ " + Form(d) + " }";
  std::string text = "{ mixture = [";
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    text += std::string(i > 0 ? ", " : "") + "{ weight = " + Float(d.weights[i]) + ", " +
            Form(d.components[i]) + " }";
  }
  return text + "] }";
}

// { waist = 0.0, shoulder = 0.05, ... } over the arm joints.
std::string JointTable(const std::array<double, kConfigArmJoints>& values) {
  std::string text = "{ ";
  for (int j = 0; j < kConfigArmJoints; ++j) {
    text += (j > 0 ? ", " : "") + ArmJointNames()[j] + " = " + Float(values[j]);
  }
  return text + " }";
}

// Every distribution of `section`, one per line; an optional one left out as a comment.
void WriteDistributions(const CampaignConfig& c, const std::string& section,
                        std::ostringstream& out) {
  for (const DistributionField& field : DistributionFields()) {
    if (field.section != section) continue;
    const std::optional<Distribution> d = GetDistribution(c, field.key());
    if (d) {
      out << field.name << " = " << DistributionToml(*d) << "\n";
    } else {
      out << "# " << field.name << ": not set (the model's)\n";
    }
  }
}

void WriteInjection(const ServoInjection& injection, std::ostringstream& out) {
  out << "\n[[servo.injection]]\n"
      << "name = " << Quote(injection.name) << "\n";
  if (!injection.action.empty()) out << "action = " << Quote(injection.action) << "\n";
  out << "motion = " << injection.motion << "\n"
      << "probability = " << Float(injection.probability) << "\n"
      << "group = " << Quote(injection.group) << "\n";
  for (int j = 0; j < kConfigArmJoints; ++j) {
    if (injection.joints[j]) {
      out << ArmJointNames()[j] << " = " << DistributionToml(*injection.joints[j]) << "\n";
    }
  }
  if (injection.scale) {
    out << "scale = " << DistributionToml(*injection.scale) << "\n"
        << "direction = " << JointTable(injection.direction) << "\n";
  }
  out << "overrides = {";
  bool first = true;
  for (const auto& [key, d] : injection.overrides) {
    out << (first ? " " : ", ") << Quote(key) << " = " << DistributionToml(d);
    first = false;
  }
  out << (first ? "}" : " }") << "\n";
}

// The `[policies.NAME]` tables, with their folder absolute.
void WriteExternalPolicies(const CampaignConfig& c, std::ostringstream& out) {
  for (const ExternalPolicySpec& spec : c.external_policies) {
    out << "\n[policies." << spec.name << "]\ncommand = [";
    for (std::size_t i = 0; i < spec.command.size(); ++i) {
      out << (i > 0 ? ", " : "") << Quote(spec.command[i]);
    }
    out << "]\ndir = " << Quote(spec.dir)
        << "\ndecision_timeout_s = " << Float(spec.decision_timeout_s) << "\n";
  }
}

}  // namespace

std::string CanonicalToml(const CampaignConfig& c) {
  std::ostringstream out;
  out << "# mend campaign config, canonical form\n\n[campaign]\n"
      << "name = " << Quote(c.name) << "\n"
      << "trials = " << c.trials << "\n"
      << "seed = " << c.seed << "\n"
      << "policies = [";
  for (std::size_t i = 0; i < c.policies.size(); ++i) {
    out << (i > 0 ? ", " : "") << Quote(c.policies[i]);
  }
  out << "]\n"
      << "budget = " << c.budget << "\n"
      << "retry_limit = " << c.retry_limit << "\n"
      << "jobs = " << c.jobs << "\n"
      << "trial_sim_limit_s = " << Float(c.trial_sim_limit_s) << "\n"
      << "trial_wall_limit_s = " << Float(c.trial_wall_limit_s) << "\n";
  if (!c.outcome_model.empty()) out << "outcome_model = " << Quote(c.outcome_model) << "\n";
  out << "\n[task]\n"
      << "plan = " << Quote(c.plan) << "\n"
      << "rock = " << Quote(c.rock) << "\n"
      << "station = " << Quote(c.station) << "\n"
      << "scene = " << Quote(c.scene) << "\n\n[rock]\n";
  WriteDistributions(c, "rock", out);
  out << "wedged_probability = " << Float(c.wedged_probability) << "\n\n[camera]\n";
  WriteDistributions(c, "camera", out);
  out << "\n[potentiometer]\n";
  WriteDistributions(c, "potentiometer", out);
  out << "\n[servo]\n"
      << "probability = " << Float(c.servo_probability) << "\n"
      << "sigma = " << JointTable(c.servo_sigma) << "\n";
  for (const ServoInjection& injection : c.injections) WriteInjection(injection, out);
  out << "\n[clutter]\n"
      << "probability = " << Float(c.clutter_probability) << "\n";
  WriteDistributions(c, "clutter", out);
  if (c.touch_sigma || c.station_survey_sigma || c.image_sigma) {  // absent: the sensors' defaults
    out << "\n[noise]\n";
    WriteDistributions(c, "noise", out);
  }
  if (c.sweep) {
    out << "\n[sweep]\n"
        << "key = " << Quote(c.sweep->key) << "\n"
        << "values = [";
    for (std::size_t i = 0; i < c.sweep->values.size(); ++i) {
      out << (i > 0 ? ", " : "") << Float(c.sweep->values[i]);
    }
    out << "]\n";
  }
  WriteExternalPolicies(c, out);
  return out.str();
}

}  // namespace mend::campaign
