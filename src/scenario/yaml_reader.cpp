#include "scenario/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace teletwin {

std::string NodeText(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

std::string NodeWhere(const YAML::Node& node, const YamlSource* source, const std::string& full_key) {
  if (source) {
    // a key replaced on the command line, or inside such a replacement
    for (const auto& k : source->overridden)
      if (full_key == k || full_key.rfind(k + ".", 0) == 0) return "--set " + k;
  }
  std::string where = source ? source->file : "<yaml>";
  if (node.IsDefined() && node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
  return where;
}

YamlMap::YamlMap(const YAML::Node& node, const YamlSource* source, std::string prefix)
    : node_(node), source_(source), prefix_(std::move(prefix)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap()) {
    throw ConfigError(NodeWhere(node_, source_, prefix_) + ": " + (prefix_.empty() ? "the document" : "key '" + prefix_ + "'") +
                      " must be a map of keys, got '" + NodeText(node_) + "'");
  }
}

std::string YamlMap::Where(const std::string& key) const {
  YAML::Node n = node_.IsMap() ? node_[key] : YAML::Node();
  return NodeWhere(n.IsDefined() ? n : node_, source_, Key(key));
}

void YamlMap::Fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(Where(key) + ": key '" + Key(key) + "': " + problem);
}

bool YamlMap::Has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }

YAML::Node YamlMap::Take(const std::string& key) {
  consumed_.insert(key);
  if (!node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node n = node_[key];
  return n;
}

namespace {

bool ParseDouble(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  const std::string& s = n.Scalar();
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

std::string Num(double v) {
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

}  // namespace

void YamlMap::Number(const std::string& key, double& value, double min, double max) {
  const YAML::Node n = Take(key);
  if (!n.IsDefined()) return;
  double v;
  if (!ParseDouble(n, v)) Fail(key, "expected a number, got '" + NodeText(n) + "'");
  if (v < min || v > max) Fail(key, "value " + NodeText(n) + " is outside [" + Num(min) + ", " + Num(max) + "]");
  value = v;
}

void YamlMap::Integer(const std::string& key, long long& value, long long min, long long max) {
  const YAML::Node n = Take(key);
  if (!n.IsDefined()) return;
  long long v = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(n.Mark(), "");
    size_t used = 0;
    v = std::stoll(n.Scalar(), &used);
    if (used != n.Scalar().size()) throw std::invalid_argument("");
  } catch (...) {
    Fail(key, "expected an integer, got '" + NodeText(n) + "'");
  }
  if (v < min || v > max) Fail(key, "value " + NodeText(n) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  value = v;
}

void YamlMap::Unsigned(const std::string& key, uint64_t& value) {
  const YAML::Node n = Take(key);
  if (!n.IsDefined()) return;
  try {
    if (!n.IsScalar() || n.Scalar().empty() || n.Scalar()[0] == '-') throw std::invalid_argument("");
    size_t used = 0;
    value = std::stoull(n.Scalar(), &used);
    if (used != n.Scalar().size()) throw std::invalid_argument("");
  } catch (...) {
    Fail(key, "expected a non-negative integer, got '" + NodeText(n) + "'");
  }
}

void YamlMap::Bool(const std::string& key, bool& value) {
  const YAML::Node n = Take(key);
  if (!n.IsDefined()) return;
  const std::string s = n.IsScalar() ? n.Scalar() : "";
  if (s == "true") value = true;
  else if (s == "false") value = false;
  else Fail(key, "expected true or false, got '" + NodeText(n) + "'");
}

void YamlMap::String(const std::string& key, std::string& value) {
  const YAML::Node n = Take(key);
  if (!n.IsDefined()) return;
  if (!n.IsScalar()) Fail(key, "expected a string, got '" + NodeText(n) + "'");
  value = n.Scalar();
}

void YamlMap::Choice(const std::string& key, std::string& value, const std::vector<std::string>& choices) {
  std::string v = value;
  String(key, v);
  for (const auto& c : choices) {
    if (c == v) {
      value = v;
      return;
    }
  }
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  Fail(key, "'" + v + "' is not one of: " + list);
}

void YamlMap::Numbers(const std::string& key, std::vector<double>& value, size_t size_required, double min, double max) {
  const YAML::Node n = Take(key);
  if (!n.IsDefined()) return;
  if (!n.IsSequence() || n.size() == 0) Fail(key, "expected a list of numbers, got '" + NodeText(n) + "'");
  if (size_required && n.size() != size_required)
    Fail(key, "expected " + std::to_string(size_required) + " numbers, got " + std::to_string(n.size()) + ": '" + NodeText(n) + "'");
  std::vector<double> out;
  for (size_t i = 0; i < n.size(); ++i) {
    double v;
    if (!ParseDouble(n[i], v)) Fail(key, "item " + std::to_string(i) + " is not a number: '" + NodeText(n[i]) + "'");
    if (v < min || v > max)
      Fail(key, "item " + std::to_string(i) + " value " + NodeText(n[i]) + " is outside [" + Num(min) + ", " + Num(max) + "]");
    out.push_back(v);
  }
  value = std::move(out);
}

std::optional<YamlMap> YamlMap::Map(const std::string& key) {
  const YAML::Node n = Take(key);
  if (!n.IsDefined()) return std::nullopt;
  return YamlMap(n, source_, Key(key));
}

YAML::Node YamlMap::Raw(const std::string& key) { return Take(key); }

void YamlMap::Finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string k = kv.first.Scalar();
    if (!consumed_.count(k)) {
      std::string known;
      for (const auto& c : consumed_) known += (known.empty() ? "" : ", ") + c;
      throw ConfigError(NodeWhere(kv.first, source_, Key(k)) + ": unknown key '" + Key(k) + "'" +
                        (known.empty() ? "" : " (known here: " + known + ")"));
    }
  }
}

YAML::Node LoadYamlFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError("file '" + path + "' does not exist");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                      ": YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": cannot read YAML: " + e.msg);
  }
}

void ApplyOverride(YAML::Node& root, const std::string& assignment, YamlSource* source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set '" + assignment + "': expected KEY=VALUE, e.g. --set duration_s=5");
  const std::string key = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + key + ": value '" + assignment.substr(eq + 1) + "' is not valid YAML: " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) {
    if (p.empty()) throw ConfigError("--set '" + assignment + "': empty key component");
    parts.push_back(p);
  }
  // walk down, creating maps; numeric components index into existing lists
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node cur = chain.back();
    if (cur.IsSequence()) {
      size_t idx = 0;
      try {
        idx = std::stoul(parts[i]);
      } catch (...) {
        throw ConfigError("--set " + key + ": '" + parts[i] + "' must be a list index");
      }
      if (idx >= cur.size()) throw ConfigError("--set " + key + ": index " + parts[i] + " is past the list's end");
      chain.push_back(cur[idx]);
    } else {
      if (cur.IsDefined() && !cur.IsNull() && !cur.IsMap())
        throw ConfigError("--set " + key + ": '" + parts[i] + "' is not a map");
      chain.push_back(cur[parts[i]]);
    }
  }
  YAML::Node parent = chain.back();
  if (parent.IsSequence()) {
    size_t idx = 0;
    try {
      idx = std::stoul(parts.back());
    } catch (...) {
      throw ConfigError("--set " + key + ": '" + parts.back() + "' must be a list index");
    }
    if (idx >= parent.size()) throw ConfigError("--set " + key + ": index past the list's end");
    parent[idx] = value;
  } else {
    parent[parts.back()] = value;
  }
  if (source) source->overridden.insert(key);
}

void ReadRotationRows(YamlMap& map, const std::string& key, Mat3& R) {
  const YAML::Node rows = map.Raw(key);
  if (!rows.IsDefined()) return;
  if (!rows.IsSequence() || rows.size() != 3) map.Fail(key, "expected 3 rows of 3 numbers, got '" + NodeText(rows) + "'");
  Mat3 M;
  for (int i = 0; i < 3; ++i) {
    YAML::Node holder;
    holder["row"] = rows[i];
    YamlMap row(holder, map.Source(), map.Key(key) + "." + std::to_string(i));
    std::vector<double> v;
    row.Numbers("row", v, 3, -1, 1);
    for (int j = 0; j < 3; ++j) M(i, j) = v[static_cast<size_t>(j)];
  }
  if (!(M * M.transpose()).isIdentity(1e-9) || M.determinant() < 0)
    map.Fail(key, "is not a rotation matrix (orthonormal, determinant +1)");
  R = M;
}

}  // namespace teletwin
