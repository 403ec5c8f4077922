#pragma once

#include <limits>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace exsim {

/// A self-describing, settable configuration field (OMPL-style): the key users write in
/// YAML and in --set, a pointer to the field, its documentation and limits.
struct Parameter {
  /// Dotted key, e.g. "robot.max_wheel_speed_mps".
  std::string key;
  /// The field it sets.
  std::variant<double*, int*, bool*, std::string*> target;
  /// One line: what it is, with units.
  std::string doc;
  /// Inclusive limits for numbers.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  /// For strings: the accepted values (empty = any).
  std::vector<std::string> choices = {};
  /// For numbers: words that stand for a value outside the limits (map.resolution_m: auto).
  std::vector<std::pair<std::string, double>> keywords = {};
};

using ParameterList = std::vector<Parameter>;

/// Sets 'key' to the text 'value'; throws InputError naming the key and what was expected
/// (unknown key, wrong type, NaN, out of limits). 'where' prefixes the message (file:line).
void setParameter(const ParameterList& params, const std::string& key, const std::string& value,
                  const std::string& where = "");
/// The parameter called 'key', or nullptr.
const Parameter* findParameter(const ParameterList& params, const std::string& key);
/// The field's current value as text (numbers round-trip exactly).
std::string parameterValue(const Parameter& p);

}  // namespace exsim
