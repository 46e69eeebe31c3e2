// MapReader: strict reading of one YAML mapping for parkrl's config readers
// (scenario specs, vehicles, sensors). Internal to src/scenario; errors are
// InputErrors "file:line: key 'a.b': what".
#pragma once

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "scenario/spec.h"

namespace parkrl {

// The shortest text that reads back to the same double ("4.6", not
// "4.5999999999999996"), for YAML writers.
inline std::string yaml_number(double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, res.ptr);
}

// Reads one YAML mapping, remembering which keys were used so that the rest
// can be reported as unknown.
class MapReader {
 public:
  MapReader(const YAML::Node& node, const std::string& file, std::string path)
      : node_(node), file_(file), path_(std::move(path)) {
    if (!node_.IsMap()) fail(node_, "", "must be a mapping");
    // yaml-cpp keeps both entries of a repeated key and node[key] finds the
    // first: a strict reader refuses the mapping instead.
    std::map<std::string, int> first_line;
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar()) continue;
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = first_line.emplace(kv.first.Scalar(), line);
      if (!fresh) fail(kv.first, kv.first.Scalar(), "given twice, first on line " + std::to_string(it->second));
    }
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& what) const {
    throw_input_error(file_, at.Mark().line + 1, "key '" + full_key(key) + "': " + what);
  }
  // "a.b" for key "b" of mapping "a": how errors name it.
  std::string full_key(const std::string& key) const {
    return key.empty() ? path_ : (path_.empty() ? key : path_ + "." + key);
  }
  // The key's line, or its mapping's when it is absent, for errors that a
  // checker elsewhere raises (a preset's name).
  int line_of(const std::string& key) const { return (has(key) ? node_[key] : node_).Mark().line + 1; }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  const YAML::Node& node() const { return node_; }

  YAML::Node take(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }

  void number(const std::string& key, double& out) {
    const YAML::Node n = take(key);
    if (!n) return;
    out = as_number(n, key);
  }
  void integer(const std::string& key, int& out) {
    const YAML::Node n = take(key);
    if (!n) return;
    const double v = as_number(n, key);
    // Range first: casting a double beyond int's range is undefined.
    if (!(std::abs(v) <= 2147483647.0) || v != std::trunc(v)) {
      fail(n, key, "must be an integer of at most 10 digits, found '" + n.Scalar() + "'");
    }
    out = static_cast<int>(v);
  }
  void boolean(const std::string& key, bool& out) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, out)) fail(n, key, "must be true or false");
  }
  // A list of numbers.
  void numbers(const std::string& key, std::vector<double>& out) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsSequence()) fail(n, key, "must be a list of numbers");
    out.clear();
    for (size_t i = 0; i < n.size(); ++i) out.push_back(as_number(n[i], key));
  }
  void text(const std::string& key, std::string& out) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsScalar()) fail(n, key, "must be a string");
    out = n.Scalar();
  }
  // A number (constant) or [lo, hi].
  void range(const std::string& key, Range& out) {
    const YAML::Node n = take(key);
    if (!n) return;
    out = as_range(n, key);
  }
  void range(const std::string& key, std::optional<Range>& out) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (n.IsNull()) {
      out.reset();
      return;
    }
    out = as_range(n, key);
  }
  template <typename Enum>
  void choice(const std::string& key, Enum& out, std::initializer_list<Enum> values) {
    const YAML::Node n = take(key);
    if (!n) return;
    std::string names;
    for (Enum v : values) {
      if (n.IsScalar() && n.Scalar() == to_string(v)) {
        out = v;
        return;
      }
      names += std::string(names.empty() ? "" : ", ") + to_string(v);
    }
    fail(n, key, "must be one of " + names + ", found '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'");
  }
  void map(const std::string& key, const std::function<void(MapReader&)>& read) {
    const YAML::Node n = take(key);
    if (!n) return;
    MapReader child(n, file_, path_.empty() ? key : path_ + "." + key);
    read(child);
    child.finish();
  }
  // Fails on the first key that no getter asked for.
  void finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (!used_.count(key)) fail(kv.first, key, "is not a known key");
    }
  }
  const std::string& file() const { return file_; }

 private:
  double as_number(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v)) {
      fail(n, key, "must be a number, found '" + (n.IsScalar() ? n.Scalar() : std::string("a ") + (n.IsMap() ? "mapping" : "list")) + "'");
    }
    // YAML's .nan and .inf, and 1e999, read as doubles that no bound can hold.
    if (!std::isfinite(v)) fail(n, key, "must be a finite number, found '" + n.Scalar() + "'");
    return v;
  }
  Range as_range(const YAML::Node& n, const std::string& key) const {
    if (n.IsScalar()) {
      const double v = as_number(n, key);
      return {v, v};
    }
    if (!n.IsSequence() || n.size() != 2) fail(n, key, "must be a number or a list [lo, hi]");
    Range r{as_number(n[0], key), as_number(n[1], key)};
    if (r.lo > r.hi) fail(n, key, "range [lo, hi] needs lo <= hi");
    return r;
  }

  YAML::Node node_;
  const std::string& file_;
  std::string path_;
  std::set<std::string> used_;
};

// Fails at the key's line, or at its mapping's line when the key is absent
// (a missing node has no position).
inline void check(bool ok, MapReader& r, const std::string& key, const std::string& what) {
  if (!ok) r.fail(r.has(key) ? r.take(key) : r.node(), key, what);
}

// Fails unless lo <= value <= hi: the documented bounds on what a spec may
// ask for (docs/input_limits.md), checked before any work is spent on it.
inline void check_within(MapReader& r, const std::string& key, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    // Whole bounds as whole numbers: "10000000", not "1e+07".
    auto text = [](double v) {
      return v == std::trunc(v) && std::abs(v) < 1e15 ? std::to_string(static_cast<long long>(v)) : yaml_number(v);
    };
    check(false, r, key, "must be in [" + text(lo) + ", " + text(hi) + "] (docs/input_limits.md), found " + text(value));
  }
}
inline void check_within(MapReader& r, const std::string& key, const Range& value, double lo, double hi) {
  check_within(r, key, value.lo, lo, hi);
  check_within(r, key, value.hi, lo, hi);
}

// Parses YAML text; a syntax error is an InputError at its line.
inline YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw_input_error(file, e.mark.line + 1, "malformed YAML: " + e.msg);
  }
}

// Deep merge: mappings merge key by key, anything else replaces (a
// curriculum lesson's `set:`, the Python module's keyword overrides).
inline YAML::Node merged_yaml(const YAML::Node& base, const YAML::Node& over) {
  if (!base.IsMap() || !over.IsMap()) return YAML::Clone(over);
  YAML::Node out = YAML::Clone(base);
  for (const auto& kv : over) {
    const std::string key = kv.first.Scalar();
    out[key] = out[key] ? merged_yaml(out[key], kv.second) : YAML::Clone(kv.second);
  }
  return out;
}

}  // namespace parkrl
