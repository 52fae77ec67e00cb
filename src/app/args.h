#pragma once
// A small, strict argument parser for subcommands: declared options only; an unknown option, a
// missing value or a bad number is a UsageError naming the option and the value.

#include <charconv>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "command.h"

namespace teletwin::app {

class Args {
 public:
  // value_options take one value ("--out DIR" or "--out=DIR"); flags take none; repeated options
  // may appear several times (e.g. --set).
  Args(const std::vector<std::string>& argv, std::set<std::string> value_options,
       std::set<std::string> flags = {}, std::set<std::string> repeated = {}) {
    for (size_t i = 0; i < argv.size(); ++i) {
      std::string a = argv[i];
      if (a.size() > 2 && a.rfind("--", 0) == 0) {
        std::string value;
        bool has_value = false;
        if (auto eq = a.find('='); eq != std::string::npos) {
          value = a.substr(eq + 1);
          a = a.substr(0, eq);
          has_value = true;
        }
        if (flags.count(a)) {
          if (has_value) throw UsageError("option " + a + " takes no value (got '" + value + "')");
          flags_.insert(a);
        } else if (value_options.count(a) || repeated.count(a)) {
          if (!has_value) {
            if (i + 1 >= argv.size()) throw UsageError("option " + a + " needs a value");
            value = argv[++i];
          }
          if (repeated.count(a)) {
            multi_[a].push_back(value);
          } else {
            if (values_.count(a)) throw UsageError("option " + a + " given twice");
            values_[a] = value;
          }
        } else {
          throw UsageError("unknown option '" + a + "'");
        }
      } else {
        positional_.push_back(a);
      }
    }
  }

  const std::vector<std::string>& Positional() const { return positional_; }
  bool Flag(const std::string& name) const { return flags_.count(name) > 0; }
  std::optional<std::string> Value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
  }
  std::string ValueOr(const std::string& name, const std::string& fallback) const {
    return Value(name).value_or(fallback);
  }
  std::vector<std::string> All(const std::string& name) const {
    auto it = multi_.find(name);
    return it == multi_.end() ? std::vector<std::string>{} : it->second;
  }
  // an integer option, checked
  std::optional<long long> Int(const std::string& name) const {
    auto v = Value(name);
    if (!v) return std::nullopt;
    long long out = 0;
    auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), out);
    if (ec != std::errc() || p != v->data() + v->size())
      throw UsageError("option " + name + " needs an integer, got '" + *v + "'");
    return out;
  }

 private:
  std::vector<std::string> positional_;
  std::set<std::string> flags_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> multi_;
};

}  // namespace teletwin::app
