#include "tools/campaign/config/config_reader.h"

#include <algorithm>
#include <cmath>

#include "core/suggest.h"

namespace mend::campaign {
namespace {

constexpr double kWeightTolerance = 1e-9;
const std::vector<std::string> kForms = {"fixed", "uniform", "normal", "mixture"};

std::string Join(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

std::string Indexed(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

}  // namespace

std::string ValueRange::Requirement() const {
  const std::string subject = what.empty() ? "must" : what + " must";
  const std::string units = unit.empty() ? "" : " " + unit;
  if (lo == -HUGE_VAL && hi == HUGE_VAL) return "";
  if (hi == HUGE_VAL) return subject + " be " + (open_lo ? "> " : ">= ") + ExactNumber(lo) + units;
  return subject + " be in " + (open_lo ? "(" : "[") + ExactNumber(lo) + ", " + ExactNumber(hi) +
         "]" + units;
}

std::string JoinKey(const std::string& prefix, const std::string& name) {
  return prefix.empty() ? name : prefix + "." + name;
}

int LineOf(const toml::node& node) {
  return static_cast<int>(node.source().begin.line);
}

std::string TypeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a floating-point number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

void ConfigReader::Error(toml::source_position at, const std::string& key,
                         const std::string& message) {
  errors_->push_back({file_, static_cast<int>(at.line), key, message});
  columns_.push_back(static_cast<int>(at.column));
}

void ConfigReader::SortByPosition() {
  const std::size_t first = errors_->size() - columns_.size();
  std::vector<std::size_t> order(columns_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const int line_a = (*errors_)[first + a].line, line_b = (*errors_)[first + b].line;
    return line_a != line_b ? line_a < line_b : columns_[a] < columns_[b];
  });
  std::vector<ConfigError> sorted;
  std::vector<int> columns;
  for (std::size_t i : order) {
    sorted.push_back((*errors_)[first + i]);
    columns.push_back(columns_[i]);
  }
  std::copy(sorted.begin(), sorted.end(), errors_->begin() + static_cast<std::ptrdiff_t>(first));
  columns_ = std::move(columns);
}

void ConfigReader::Record(const std::string& key, const toml::node& node) {
  key_lines_->emplace(key, LineOf(node));
}

void ConfigReader::CheckKeys(const toml::table& table, const std::string& prefix,
                             const std::vector<std::string>& allowed, const std::string& what) {
  for (auto&& [k, v] : table) {
    const std::string name(k.str());
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    std::string hint = core::DidYouMean(name, allowed);
    if (hint.empty()) hint = "; " + what + " takes " + Join(allowed);
    Error(k.source().begin, JoinKey(prefix, name),
          std::string(v.is_table() ? "unknown table" : "unknown key") + hint);
  }
}

std::optional<int64_t> ConfigReader::Integer(const toml::table& table, const std::string& prefix,
                                             const std::string& name, int64_t lo, int64_t hi) {
  const toml::node* node = table.get(name);
  if (node == nullptr) return std::nullopt;
  const std::string key = JoinKey(prefix, name);
  Record(key, *node);
  if (!node->is_integer()) {
    Error(*node, key, "expected an integer, got " + TypeName(*node));
    return std::nullopt;
  }
  const int64_t v = node->as_integer()->get();
  if (v < lo || v > hi) {
    Error(*node, key,
          "got " + std::to_string(v) + "; must be in " + std::to_string(lo) + ".." +
              std::to_string(hi));
    return std::nullopt;
  }
  return v;
}

std::optional<double> ConfigReader::Number(const toml::table& table, const std::string& prefix,
                                           const std::string& name, const ValueRange& range) {
  const toml::node* node = table.get(name);
  if (node == nullptr) return std::nullopt;
  Record(JoinKey(prefix, name), *node);
  return NumberOf(*node, JoinKey(prefix, name), range);
}

std::optional<std::string> ConfigReader::String(const toml::table& table, const std::string& prefix,
                                                const std::string& name) {
  const toml::node* node = table.get(name);
  if (node == nullptr) return std::nullopt;
  const std::string key = JoinKey(prefix, name);
  Record(key, *node);
  if (!node->is_string()) {
    Error(*node, key, "expected a string, got " + TypeName(*node));
    return std::nullopt;
  }
  return node->as_string()->get();
}

std::optional<Distribution> ConfigReader::Dist(const toml::table& table, const std::string& prefix,
                                               const std::string& name, const ValueRange& range) {
  const toml::node* node = table.get(name);
  if (node == nullptr) return std::nullopt;
  Record(JoinKey(prefix, name), *node);
  return DistributionOf(*node, JoinKey(prefix, name), range);
}

std::optional<double> ConfigReader::NumberOf(const toml::node& node, const std::string& key,
                                             const ValueRange& range) {
  if (!node.is_number()) {
    Error(node, key, "expected a number, got " + TypeName(node));
    return std::nullopt;
  }
  const double v = node.value<double>().value_or(0);
  if (!std::isfinite(v)) {
    Error(node, key, "expected a finite number, got " + ExactNumber(v));
    return std::nullopt;
  }
  if (!range.Contains(v)) {
    Error(node, key, "got " + ExactNumber(v) + "; " + range.Requirement());
    return std::nullopt;
  }
  return v;
}

std::optional<Distribution> ConfigReader::DistributionOf(const toml::node& node,
                                                         const std::string& key,
                                                         const ValueRange& range) {
  if (node.is_number()) {
    const std::optional<double> v = NumberOf(node, key, range);
    if (!v) return std::nullopt;
    return Distribution::Fixed(*v);
  }
  if (!node.is_table()) {
    Error(node, key,
          "expected a distribution (a number, or a table such as { uniform = [a, b] }), got " +
              TypeName(node));
    return std::nullopt;
  }
  std::optional<Distribution> d = DistributionTable(*node.as_table(), key, false);
  if (d) CheckRange(*d, node, key, range);
  return d;
}

std::optional<Distribution> ConfigReader::DistributionTable(const toml::table& table,
                                                            const std::string& key,
                                                            bool component) {
  std::vector<std::string> allowed = kForms;
  allowed.push_back("clip");
  if (component) allowed.insert(allowed.begin(), "weight");
  CheckKeys(table, key, allowed, "a distribution");
  std::vector<std::string> forms;
  for (const std::string& form : kForms) {
    if (table.contains(form)) forms.push_back(form);
  }
  if (forms.empty()) {
    Error(table, key, "a distribution needs one of " + Join(kForms));
    return std::nullopt;
  }
  if (forms.size() > 1) {
    Error(LineOf(*table.get(forms[1])), key,
          "a distribution takes one of " + Join(kForms) + ", not both '" + forms[0] + "' and '" +
              forms[1] + "'");
    return std::nullopt;
  }
  const std::string& form = forms[0];
  const toml::node& value = *table.get(form);
  const toml::node* clip = table.get("clip");
  if (clip != nullptr && form != "normal") {
    Error(*clip, key + ".clip", "clip applies to a normal distribution only");
    return std::nullopt;
  }
  if (form == "fixed") {
    const std::optional<double> v = NumberOf(value, key + ".fixed", {});
    return v ? std::optional(Distribution::Fixed(*v)) : std::nullopt;
  }
  if (form == "mixture") {
    if (!component) return Mixture(value, key + ".mixture");
    Error(value, key + ".mixture", "a mixture component cannot be a mixture");
    return std::nullopt;
  }
  const auto pair =
      Pair(value, key + "." + form, form == "uniform" ? "[min, max]" : "[mean, sigma]");
  if (!pair) return std::nullopt;
  const auto [a, b] = *pair;
  if (form == "uniform") {
    if (a <= b && !std::isfinite(b - a)) {
      Error(value, key + ".uniform",
            "the width max - min of [" + ExactNumber(a) + ", " + ExactNumber(b) +
                "] overflows a double; give a narrower range");
      return std::nullopt;
    }
    if (a <= b) return Distribution::Uniform(a, b);
    Error(value, key + ".uniform",
          "expected min <= max, got [" + ExactNumber(a) + ", " + ExactNumber(b) + "]");
    return std::nullopt;
  }
  if (b < 0) {
    Error(value, key + ".normal", "the sigma must be >= 0, got " + ExactNumber(b));
    return std::nullopt;
  }
  if (!std::isfinite(std::abs(a) + 40 * b)) {
    Error(value, key + ".normal",
          "mean " + ExactNumber(a) + " and sigma " + ExactNumber(b) +
              " give draws that overflow a double; give smaller ones");
    return std::nullopt;
  }
  Distribution d = Distribution::Normal(a, b);
  if (clip == nullptr) return d;
  const auto bounds = Pair(*clip, key + ".clip", "[lo, hi]");
  if (!bounds) return std::nullopt;
  if (bounds->first > bounds->second) {
    Error(*clip, key + ".clip",
          "expected lo <= hi, got [" + ExactNumber(bounds->first) + ", " +
              ExactNumber(bounds->second) + "]");
    return std::nullopt;
  }
  d.lo = bounds->first;
  d.hi = bounds->second;
  return d;
}

std::optional<Distribution> ConfigReader::Mixture(const toml::node& node, const std::string& key) {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->empty()) {
    Error(node, key,
          "expected a non-empty array of components such as { weight = 0.5, uniform = [a, b] }");
    return std::nullopt;
  }
  Distribution mixture;
  mixture.kind = Distribution::Kind::kMixture;
  bool ok = true;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_key = Indexed(key, i);
    if (!element.is_table()) {
      Error(element, element_key,
            "expected a component such as { weight = 0.5, fixed = 0 }, got " + TypeName(element));
      ok = false;
      continue;
    }
    const toml::table& table = *element.as_table();
    std::optional<double> weight;
    if (const toml::node* w = table.get("weight"); w != nullptr) {
      weight = NumberOf(*w, element_key + ".weight", {0, HUGE_VAL, true, "a weight", ""});
    } else {
      Error(element, element_key, "a mixture component needs a weight");
    }
    std::optional<Distribution> d = DistributionTable(table, element_key, true);
    if (!weight || !d) {
      ok = false;
      continue;
    }
    mixture.weights.push_back(*weight);
    mixture.components.push_back(*d);
  }
  if (!ok) return std::nullopt;
  double sum = 0;
  for (double w : mixture.weights) sum += w;
  if (std::fabs(sum - 1) > kWeightTolerance) {
    Error(node, key, "the weights sum to " + ExactNumber(sum) + ", not 1");
    return std::nullopt;
  }
  return mixture;
}

std::optional<std::pair<double, double>> ConfigReader::Pair(const toml::node& node,
                                                            const std::string& key,
                                                            const char* form) {
  const toml::array* array = node.as_array();
  if (array == nullptr || array->size() != 2 || !array->get(0)->is_number() ||
      !array->get(1)->is_number()) {
    Error(node, key, std::string("expected ") + form + ", an array of two numbers");
    return std::nullopt;
  }
  const std::optional<double> a = NumberOf(*array->get(0), key, {});
  const std::optional<double> b = NumberOf(*array->get(1), key, {});
  if (!a || !b) return std::nullopt;
  return std::pair(*a, *b);
}

void ConfigReader::CheckRange(const Distribution& d, const toml::node& node, const std::string& key,
                              const ValueRange& range) {
  const double lowest = d.Lowest(), highest = d.Highest();
  if (range.Contains(lowest) && range.Contains(highest)) return;
  const double bad = range.Contains(lowest) ? highest : lowest;
  std::string message;
  if (d.kind == Distribution::Kind::kFixed) {
    message = "got " + ExactNumber(bad) + "; " + range.Requirement();
  } else if (std::fabs(bad) >= 1e300) {
    message = d.ToString() + " is unbounded; " + range.Requirement() + " (add clip = [lo, hi])";
  } else {
    message = d.ToString() + " can draw " + ExactNumber(bad) + "; " + range.Requirement();
  }
  Error(node, key, message);
}

std::optional<std::vector<double>> ConfigReader::NamedNumbers(const toml::node& node,
                                                              const std::string& key,
                                                              const std::vector<std::string>& names,
                                                              const ValueRange& range) {
  std::vector<double> values(names.size(), 0.0);
  bool ok = true;
  if (const toml::table* table = node.as_table(); table != nullptr) {
    CheckKeys(*table, key, names, key);
    for (std::size_t i = 0; i < names.size(); ++i) {
      const toml::node* v = table->get(names[i]);
      if (v == nullptr) continue;
      const std::optional<double> number = NumberOf(*v, JoinKey(key, names[i]), range);
      ok = ok && number.has_value();
      values[i] = number.value_or(0);
    }
  } else if (const toml::array* array = node.as_array(); array != nullptr) {
    if (array->size() != names.size()) {
      Error(node, key,
            "expected " + std::to_string(names.size()) + " numbers (" + Join(names) + "), got " +
                std::to_string(array->size()));
      return std::nullopt;
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      const std::optional<double> number = NumberOf(*array->get(i), Indexed(key, i), range);
      ok = ok && number.has_value();
      values[i] = number.value_or(0);
    }
  } else {
    Error(node, key,
          "expected a table such as { " + names[0] + " = 0.001 } or an array of " +
              std::to_string(names.size()) + " numbers, got " + TypeName(node));
    return std::nullopt;
  }
  if (!ok) return std::nullopt;
  return values;
}

}  // namespace mend::campaign
