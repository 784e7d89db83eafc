// A small typed reader over yaml-cpp nodes, private to the scenario loader.
//
// Every node carries its full dotted key path ("vehicles[1].start.position")
// and the 1-based source line to report for it (the line of its key when it
// is a mapping value, its own line when it is a list item). Problems go to one
// Document per file, which keeps only the first (ARCHITECTURE.md, Errors: one
// message naming file, line and key); once a document has failed, every later
// read is a no-op that leaves its output untouched.
//
// A mapping is opened with the keys its reader allows and requires, so a typo
// is reported as an unknown key (with the closest allowed key) before the
// missing key it was meant to be.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "uavtb/core/status.h"
#include "uavtb/core/types.h"

namespace uavtb::scenarios::yaml_reader {

using Keys = std::vector<std::string_view>;

// The first error of one source file.
class Document {
 public:
  explicit Document(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  // Keeps the first failure only; line <= 0 and an empty key are omitted.
  void Fail(int line, const std::string& key, const std::string& what);
  bool failed() const { return !status_.ok(); }
  const Status& status() const { return status_; }
  // The key and the reason of the first failure, unformatted (to re-report
  // a problem found in a derived node, e.g. a drawn copy, at its source line).
  const std::string& first_key() const { return first_key_; }
  const std::string& first_what() const { return first_what_; }

 private:
  std::string file_;
  Status status_;
  std::string first_key_, first_what_;
};

// Bounds on a number; the message names the bound that is violated
// ("rate_hz must be > 0, got -5").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  // The violated bound, e.g. "> 0", or nothing when v is inside.
  std::optional<std::string> Violated(double v) const;
};
constexpr Range kAnyNumber{};
constexpr Range Above(double lo) { return {lo, kAnyNumber.hi, true, false}; }
constexpr Range AtLeast(double lo) { return {lo, kAnyNumber.hi, false, false}; }
constexpr Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range Exclusive(double lo, double hi) { return {lo, hi, true, true}; }
constexpr Range AboveUpTo(double lo, double hi) { return {lo, hi, true, false}; }

// "12", "0.002", "1e+06": six significant digits, for bounds in messages.
using uavtb::FormatNumber;  // core/status.h

// The closest candidate by edit distance (transpositions count one), if it is
// close enough to be what was meant.
std::optional<std::string> Suggest(std::string_view word, const Keys& candidates);
// " (did you mean 'x'?)", " (known: a, b, c)" or " (none are defined)": ends
// a message about `word`.
std::string SuggestionSuffix(std::string_view word, const Keys& candidates);

// [A-Za-z0-9_]+, and '-' too when allow_dash.
bool IsIdentifier(std::string_view s, bool allow_dash);

// Parses `yaml` as exactly one YAML document whose root is a mapping; the
// error names `source_name` and the line (not YAML, empty, several documents,
// a list or scalar at the top).
StatusOr<YAML::Node> ParseMappingDocument(const std::string& yaml, const std::string& source_name);

class Value {
 public:
  Value(Document& doc, YAML::Node node, std::string path, int line)
      : doc_(&doc), node_(std::move(node)), path_(std::move(path)), line_(line) {}

  Document& doc() const { return *doc_; }
  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  int line() const { return line_; }
  // Last component of the path ("rate_hz", "position[1]"), for messages.
  std::string leaf() const;
  // "'abc'", "the string '5'" (quoted), "a list", "a mapping", "an empty
  // value": what was found instead.
  std::string Describe() const;

  void Fail(const std::string& what) const { doc_->Fail(line_, path_, what); }
  bool failed() const { return doc_->failed(); }

  // Typed reads: nullopt after reporting why (or when the document has failed).
  std::optional<double> AsNumber(const Range& range = kAnyNumber) const;
  std::optional<int> AsInt(const Range& range = kAnyNumber) const;
  std::optional<std::uint64_t> AsUint64() const;
  std::optional<bool> AsBool() const;
  std::optional<std::string> AsString() const;
  std::optional<Vec3> AsVec3(const Range& each = kAnyNumber) const;
  std::optional<Vec2> AsVec2(const Range& each = kAnyNumber) const;
  // Items carry paths "<path>[i]" and their own lines.
  std::optional<std::vector<Value>> AsList() const;
  // A child of a mapping without opening it (to dispatch on `type` first).
  std::optional<Value> Peek(std::string_view key) const;

 private:
  template <int N>
  std::optional<Eigen::Matrix<double, N, 1>> AsVector(const Range& each) const;
  Document* doc_;
  YAML::Node node_;
  std::string path_;
  int line_;
};

class Map {
 public:
  // Opens `v` as a mapping. Reports, in this order: not a mapping; a key that
  // is not a plain scalar, repeated, or outside `allowed` (with a suggestion);
  // the first key of `required` that is absent (at the mapping's line).
  static std::optional<Map> Open(const Value& v, const Keys& allowed, const Keys& required = {});

  const Value& self() const { return self_; }
  bool Has(std::string_view key) const { return Get(key).has_value(); }
  std::optional<Value> Get(std::string_view key) const;

  // Optional keys: `out` keeps its default when the key is absent or bad.
  void Read(std::string_view key, double& out, const Range& range = kAnyNumber) const;
  void Read(std::string_view key, std::optional<double>& out,
            const Range& range = kAnyNumber) const;
  void Read(std::string_view key, int& out, const Range& range = kAnyNumber) const;
  void Read(std::string_view key, std::uint64_t& out) const;
  void Read(std::string_view key, bool& out) const;
  void Read(std::string_view key, std::string& out) const;
  void Read(std::string_view key, Vec3& out, const Range& each = kAnyNumber) const;
  void Read(std::string_view key, Vec2& out, const Range& each = kAnyNumber) const;
  // A name matching IsIdentifier.
  void ReadName(std::string_view key, std::string& out, bool allow_dash = false) const;
  // One of `choices`; `what` names the kind in the message ("vehicle type").
  void ReadChoice(std::string_view key, std::string& out, const Keys& choices,
                  const std::string& what) const;

 private:
  explicit Map(Value self) : self_(std::move(self)) {}
  Value self_;
  std::vector<std::pair<std::string, Value>> entries_;
};

// An options struct field set by its key in a scenario (a table of these
// lists a block's keys, ranges and targets in one place). `range` applies to
// numbers (each component of a Vec3), not to bools or strings.
template <class Options>
struct Field {
  std::string_view key;
  std::variant<double Options::*, int Options::*, bool Options::*, Vec3 Options::*,
               Vec2 Options::*, std::string Options::*>
      member;
  Range range = kAnyNumber;
};

// Reads every field of `fields` that `m` holds into `out`.
template <class Options>
void ReadFieldValues(const Map& m, std::span<const Field<Options>> fields, Options& out) {
  for (const auto& f : fields) {
    std::visit(
        [&](auto member) {
          using Member = decltype(member);
          if constexpr (std::is_same_v<Member, bool Options::*> ||
                        std::is_same_v<Member, std::string Options::*>) {
            m.Read(f.key, out.*member);
          } else {
            m.Read(f.key, out.*member, f.range);
          }
        },
        f.member);
  }
}

// Opens block `key` of `parent` (if present) with the fields' keys and reads
// every field that is given.
template <class Options, std::size_t N>
std::optional<Map> ReadFields(const Map& parent, std::string_view key,
                              const Field<Options> (&fields)[N], Options& out) {
  const std::optional<Value> block = parent.Get(key);
  if (!block) return std::nullopt;
  Keys keys;
  for (const auto& f : fields) keys.push_back(f.key);
  std::optional<Map> m = Map::Open(*block, keys);
  if (m) ReadFieldValues(*m, std::span<const Field<Options>>(fields), out);
  return m;
}

// Reads `fields` from the mapping `item` itself, which may also hold the
// keys in `extra` (e.g. an injector's `type`); unknown keys are errors.
template <class Options>
std::optional<Map> ReadFieldsInline(const Value& item, const Keys& extra,
                                    std::span<const Field<Options>> fields, Options& out) {
  Keys keys = extra;
  for (const auto& f : fields) keys.push_back(f.key);
  std::optional<Map> m = Map::Open(item, keys);
  if (m) ReadFieldValues(*m, fields, out);
  return m;
}

}  // namespace uavtb::scenarios::yaml_reader
