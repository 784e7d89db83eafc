#include "uavtb/scenarios/config/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace uavtb::scenarios::yaml_reader {
namespace {

std::string Join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

// Optimal string alignment distance: Levenshtein plus adjacent transpositions,
// so "vehicels" is one edit from "vehicles".
std::size_t EditDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

// YAML 1.2 core schema booleans only ("yes"/"on" are strings there).
std::optional<bool> ParseBool(const std::string& s) {
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

template <class T>
std::optional<T> ParseWhole(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  T v{};
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

bool IsQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

}  // namespace

void Document::Fail(int line, const std::string& key, const std::string& what) {
  if (failed()) return;
  first_key_ = key;
  first_what_ = what;
  status_ = Status::Error(InputErrorMessage(file_, line, key, what));
}

std::optional<std::string> Range::Violated(double v) const {
  if (lo_open ? !(v > lo) : !(v >= lo)) return (lo_open ? "> " : ">= ") + FormatNumber(lo);
  if (hi_open ? !(v < hi) : !(v <= hi)) return (hi_open ? "< " : "<= ") + FormatNumber(hi);
  return std::nullopt;
}

std::optional<std::string> Suggest(std::string_view word, const Keys& candidates) {
  const std::size_t limit = word.size() >= 6 ? 2 : 1;
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (std::string_view c : candidates) {
    const std::size_t d = EditDistance(word, c);
    if (d < best_distance && d < c.size()) {
      best = std::string(c);
      best_distance = d;
    }
  }
  return best;
}

std::string SuggestionSuffix(std::string_view word, const Keys& candidates) {
  if (candidates.empty()) return " (none are defined)";
  if (auto s = Suggest(word, candidates)) return " (did you mean '" + *s + "'?)";
  std::string known;
  for (std::string_view c : candidates) known += (known.empty() ? "" : ", ") + std::string(c);
  return " (known: " + known + ")";
}

bool IsIdentifier(std::string_view s, bool allow_dash) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [allow_dash](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           (allow_dash && c == '-');
  });
}

std::string Value::leaf() const {
  const std::size_t dot = path_.rfind('.');
  return dot == std::string::npos ? path_ : path_.substr(dot + 1);
}

std::string Value::Describe() const {
  if (node_.IsSequence()) return "a list";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsScalar()) return (IsQuoted(node_) ? "the string '" : "'") + node_.Scalar() + "'";
  return "an empty value";
}

std::optional<double> Value::AsNumber(const Range& range) const {
  if (failed()) return std::nullopt;
  if (!node_.IsScalar()) {
    Fail("expected a number, got " + Describe());
    return std::nullopt;
  }
  const std::string& text = node_.Scalar();
  const std::optional<double> v = IsQuoted(node_) ? std::nullopt : ParseWhole<double>(text);
  if (!v || !std::isfinite(*v)) {
    Fail("expected a number, got " + Describe());
    return std::nullopt;
  }
  if (auto bound = range.Violated(*v)) {
    Fail(leaf() + " must be " + *bound + ", got " + text);
    return std::nullopt;
  }
  return v;
}

std::optional<int> Value::AsInt(const Range& range) const {
  if (failed()) return std::nullopt;
  const std::optional<int> v =
      node_.IsScalar() && !IsQuoted(node_) ? ParseWhole<int>(node_.Scalar()) : std::nullopt;
  if (!v) {
    Fail("expected an integer, got " + Describe());
    return std::nullopt;
  }
  if (auto bound = range.Violated(*v)) {
    Fail(leaf() + " must be " + *bound + ", got " + node_.Scalar());
    return std::nullopt;
  }
  return v;
}

std::optional<std::uint64_t> Value::AsUint64() const {
  if (failed()) return std::nullopt;
  const bool scalar = node_.IsScalar() && !IsQuoted(node_);
  const std::optional<std::uint64_t> v =
      scalar ? ParseWhole<std::uint64_t>(node_.Scalar()) : std::nullopt;
  if (!v) {
    Fail("expected a non-negative integer, got " + Describe());
    return std::nullopt;
  }
  return v;
}

std::optional<bool> Value::AsBool() const {
  if (failed()) return std::nullopt;
  const std::optional<bool> v =
      node_.IsScalar() && !IsQuoted(node_) ? ParseBool(node_.Scalar()) : std::nullopt;
  if (!v) Fail("expected true or false, got " + Describe());
  return v;
}

std::optional<std::string> Value::AsString() const {
  if (failed()) return std::nullopt;
  if (!node_.IsScalar()) {
    Fail("expected a string, got " + Describe());
    return std::nullopt;
  }
  return node_.Scalar();
}

template <int N>
std::optional<Eigen::Matrix<double, N, 1>> Value::AsVector(const Range& each) const {
  if (failed()) return std::nullopt;
  if (!node_.IsSequence() || node_.size() != N) {
    Fail("expected a list of " + std::to_string(N) + " numbers, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) + " items" : Describe()));
    return std::nullopt;
  }
  const std::vector<Value> items = *AsList();
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    const std::optional<double> v = items[i].AsNumber(each);
    if (!v) return std::nullopt;
    out[i] = *v;
  }
  return out;
}

std::optional<Vec3> Value::AsVec3(const Range& each) const { return AsVector<3>(each); }
std::optional<Vec2> Value::AsVec2(const Range& each) const { return AsVector<2>(each); }

std::optional<std::vector<Value>> Value::AsList() const {
  if (failed()) return std::nullopt;
  if (!node_.IsSequence()) {
    Fail("expected a list, got " + Describe());
    return std::nullopt;
  }
  std::vector<Value> items;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    items.emplace_back(*doc_, item, path_ + "[" + std::to_string(i) + "]", item.Mark().line + 1);
  }
  return items;
}

std::optional<Value> Value::Peek(std::string_view key) const {
  if (!node_.IsMap()) return std::nullopt;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return Value(*doc_, it->second, Join(path_, key), it->first.Mark().line + 1);
    }
  }
  return std::nullopt;
}

std::optional<Map> Map::Open(const Value& v, const Keys& allowed, const Keys& required) {
  if (v.failed()) return std::nullopt;
  if (!v.node().IsMap()) {
    v.Fail("expected a mapping, got " + v.Describe());
    return std::nullopt;
  }
  Map m(v);
  for (auto it = v.node().begin(); it != v.node().end(); ++it) {
    const int key_line = it->first.Mark().line + 1;
    if (!it->first.IsScalar()) {
      v.doc().Fail(key_line, v.path(), "keys must be plain strings");
      return std::nullopt;
    }
    const std::string key = it->first.Scalar();
    const std::string path = Join(v.path(), key);
    if (auto first = m.Get(key)) {
      v.doc().Fail(key_line, path,
                   "duplicate key (first given at line " + std::to_string(first->line()) + ")");
      return std::nullopt;
    }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      v.doc().Fail(key_line, path, "unknown key '" + key + "'" + SuggestionSuffix(key, allowed));
      return std::nullopt;
    }
    m.entries_.emplace_back(key, Value(v.doc(), it->second, path, key_line));
  }
  for (std::string_view key : required) {
    if (!m.Has(key)) {
      v.doc().Fail(v.line(), Join(v.path(), key), "required key is missing");
      return std::nullopt;
    }
  }
  return m;
}

std::optional<Value> Map::Get(std::string_view key) const {
  for (const auto& [k, v] : entries_) {
    if (k == key) return v;
  }
  return std::nullopt;
}

void Map::Read(std::string_view key, double& out, const Range& range) const {
  if (auto v = Get(key)) out = v->AsNumber(range).value_or(out);
}

void Map::Read(std::string_view key, std::optional<double>& out, const Range& range) const {
  if (auto v = Get(key)) {
    if (auto x = v->AsNumber(range)) out = x;
  }
}

void Map::Read(std::string_view key, int& out, const Range& range) const {
  if (auto v = Get(key)) out = v->AsInt(range).value_or(out);
}

void Map::Read(std::string_view key, std::uint64_t& out) const {
  if (auto v = Get(key)) out = v->AsUint64().value_or(out);
}

void Map::Read(std::string_view key, bool& out) const {
  if (auto v = Get(key)) out = v->AsBool().value_or(out);
}

void Map::Read(std::string_view key, std::string& out) const {
  if (auto v = Get(key)) out = v->AsString().value_or(out);
}

void Map::Read(std::string_view key, Vec3& out, const Range& each) const {
  if (auto v = Get(key)) out = v->AsVec3(each).value_or(out);
}

void Map::Read(std::string_view key, Vec2& out, const Range& each) const {
  if (auto v = Get(key)) out = v->AsVec2(each).value_or(out);
}

void Map::ReadName(std::string_view key, std::string& out, bool allow_dash) const {
  const std::optional<Value> v = Get(key);
  if (!v) return;
  const std::optional<std::string> s = v->AsString();
  if (!s) return;
  if (!IsIdentifier(*s, allow_dash)) {
    v->Fail(std::string(key) + " must match " + (allow_dash ? "[A-Za-z0-9_-]+" : "[A-Za-z0-9_]+") +
            ", got '" + *s + "'");
    return;
  }
  out = *s;
}

void Map::ReadChoice(std::string_view key, std::string& out, const Keys& choices,
                     const std::string& what) const {
  const std::optional<Value> v = Get(key);
  if (!v) return;
  const std::optional<std::string> s = v->AsString();
  if (!s) return;
  if (std::find(choices.begin(), choices.end(), *s) == choices.end()) {
    v->Fail("unknown " + what + " '" + *s + "'" + SuggestionSuffix(*s, choices));
    return;
  }
  out = *s;
}

StatusOr<YAML::Node> ParseMappingDocument(const std::string& yaml, const std::string& source_name) {
  auto error = [&](int line, const std::string& what) {
    return Status::Error(InputErrorMessage(source_name, line, "", what));
  };
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml);
  } catch (const YAML::ParserException& e) {
    return error(e.mark.line + 1, "not valid YAML: " + e.msg);
  }
  if (docs.empty() || docs[0].IsNull()) return error(0, "not a YAML mapping (the file is empty)");
  if (docs.size() > 1) return error(docs[1].Mark().line + 1, "more than one YAML document");
  if (!docs[0].IsMap()) {
    return error(docs[0].Mark().line + 1, std::string("not a YAML mapping (got a ") +
                                              (docs[0].IsSequence() ? "list" : "scalar") + ")");
  }
  return docs[0];
}

}  // namespace uavtb::scenarios::yaml_reader
