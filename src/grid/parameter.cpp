#include "grid/parameter.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "grid/error.h"
#include "grid/format_number.h"

namespace exsim {

namespace {

std::string prefix(const std::string& where) {
  return where.empty() ? std::string() : where + ": ";
}

std::string limitsText(const Parameter& p) {
  // Appended piece by piece: "[" + std::string&& trips GCC 12's -Wrestrict false positive.
  std::string text = "[";
  text += formatNumber(p.min);
  text += ", ";
  text += formatNumber(p.max);
  text += "]";
  return text;
}

double parseNumber(const Parameter& p, const std::string& value, const std::string& where) {
  for (const auto& [word, kv] : p.keywords)
    if (value == word) return kv;
  double v = 0.0;
  const char* b = value.data();
  const char* e = b + value.size();
  auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || ptr != e || value.empty()) {
    std::string words;
    for (const auto& kw : p.keywords) words += ", " + kw.first;
    throw InputError(prefix(where) + p.key + ": expected a number" + words + ", got '" + value +
                     "'");
  }
  if (!std::isfinite(v))
    throw InputError(prefix(where) + p.key + ": expected a finite number, got '" + value + "'");
  if (v < p.min || v > p.max) {
    std::string words;
    for (const auto& kw : p.keywords) words += " or " + kw.first;
    throw InputError(prefix(where) + p.key + ": " + value +
                     " is out of range, expected a value in " + limitsText(p) + words);
  }
  return v;
}

}  // namespace

const Parameter* findParameter(const ParameterList& params, const std::string& key) {
  for (const auto& p : params) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

void setParameter(const ParameterList& params, const std::string& key, const std::string& value,
                  const std::string& where) {
  const Parameter* p = findParameter(params, key);
  if (!p)
    throw InputError(prefix(where) + "unknown key '" + key + "' (exsim config lists every key)");
  if (auto* d = std::get_if<double*>(&p->target)) {
    **d = parseNumber(*p, value, where);
  } else if (auto* i = std::get_if<int*>(&p->target)) {
    const double v = parseNumber(*p, value, where);
    if (v != std::floor(v))
      throw InputError(prefix(where) + key + ": expected an integer, got '" + value + "'");
    **i = static_cast<int>(v);
  } else if (auto* bl = std::get_if<bool*>(&p->target)) {
    if (value == "true" || value == "1" || value == "on" || value == "yes") {
      **bl = true;
    } else if (value == "false" || value == "0" || value == "off" || value == "no") {
      **bl = false;
    } else {
      throw InputError(prefix(where) + key + ": expected true or false, got '" + value + "'");
    }
  } else if (auto* s = std::get_if<std::string*>(&p->target)) {
    if (!p->choices.empty()) {
      bool ok = false;
      std::string all;
      for (const auto& c : p->choices) {
        ok = ok || c == value;
        all += (all.empty() ? "" : ", ") + c;
      }
      if (!ok)
        throw InputError(prefix(where) + key + ": expected one of " + all + ", got '" + value +
                         "'");
    }
    **s = value;
  }
}

std::string parameterValue(const Parameter& p) {
  if (auto* d = std::get_if<double*>(&p.target)) {
    for (const auto& [word, v] : p.keywords)
      if (**d == v) return word;
    return formatNumber(**d);
  }
  if (auto* i = std::get_if<int*>(&p.target)) return std::to_string(**i);
  if (auto* b = std::get_if<bool*>(&p.target)) return **b ? "true" : "false";
  return *std::get<std::string*>(p.target);
}

}  // namespace exsim
