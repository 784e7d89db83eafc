// MOTChallenge text files (mot_metrics.h): parsing with messages that name
// the line and column, and writing.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string_view>

#include "uavtb/perception/metrics/mot_metrics.h"

namespace uavtb::perception {
namespace {

constexpr int kRequiredColumns = 6;
constexpr int kNamedColumns = 10;
constexpr const char* kColumnNames[kNamedColumns] = {"frame", "id",   "x", "y", "w",
                                                     "h",     "conf", "X", "Y", "Z"};

std::string ColumnKey(int column) {
  std::string key = "column " + std::to_string(column + 1);
  if (column < kNamedColumns) {
    key += " (";
    key += kColumnNames[column];
    key += ')';
  }
  return key;
}

std::string_view Trim(std::string_view s) {
  const size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

// Comma-separated; a line without commas is blank-separated.
std::vector<std::string_view> SplitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  const bool commas = line.find(',') != std::string_view::npos;
  size_t pos = 0;
  while (pos <= line.size()) {
    if (!commas) {
      pos = line.find_first_not_of(" \t\r", pos);
      if (pos == std::string_view::npos) break;
    }
    size_t end = line.find_first_of(commas ? "," : " \t\r", pos);
    if (end == std::string_view::npos) end = line.size();
    fields.push_back(Trim(line.substr(pos, end - pos)));
    pos = end + 1;
  }
  return fields;
}

// A finite number, read locale-independently (std::from_chars); false on
// anything else, including "inf" and "nan".
bool ParseNumber(std::string_view field, double* out) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, *out);
  return ec == std::errc() && ptr == end && std::isfinite(*out);
}

// Reads field `column` of a row; returns the error text or "".
std::string ReadField(std::string_view field, int column, MotRow* row) {
  if (field.empty()) return "empty";
  double v = 0;
  if (!ParseNumber(field, &v)) return "not a number: '" + std::string(field) + "'";
  if (column <= 1) {
    if (v != std::floor(v) || std::abs(v) > std::numeric_limits<int>::max()) {
      return "not an integer: " + std::string(field);
    }
    if (column == 0 && v < 0) return "negative frame number " + std::string(field);
    (column == 0 ? row->frame : row->id) = static_cast<int>(v);
    return "";
  }
  if (column == 4 && v < 0) return "negative width " + std::string(field);
  if (column == 5 && v < 0) return "negative height " + std::string(field);
  double* const targets[] = {&row->x,    &row->y,       &row->w,       &row->h,
                             &row->conf, &row->world_x, &row->world_y, &row->world_z};
  *targets[column - 2] = v;  // column < kNamedColumns: later columns are not read
  return "";
}

void AppendNumber(std::string* out, double v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out->append(buf, ec == std::errc() ? ptr : buf);
}

}  // namespace

StatusOr<std::vector<MotRow>> ParseMotText(const std::string& text, const std::string& name) {
  std::vector<MotRow> rows;
  std::istringstream in(text);
  std::string line;
  for (int line_no = 1; std::getline(in, line); ++line_no) {
    if (Trim(line).empty()) continue;
    const std::vector<std::string_view> fields = SplitFields(line);
    const int n = static_cast<int>(fields.size());
    if (n < kRequiredColumns) {
      return Status::Error(InputErrorMessage(
          name, line_no, ColumnKey(n),
          "missing: a row needs at least 6 columns (frame,id,x,y,w,h), this one has " +
              std::to_string(n)));
    }
    MotRow row;
    for (int c = 0; c < std::min(n, kNamedColumns); ++c) {
      const std::string error = ReadField(fields[c], c, &row);
      if (!error.empty()) {
        return Status::Error(InputErrorMessage(name, line_no, ColumnKey(c), error));
      }
    }
    rows.push_back(row);
  }
  return rows;
}

StatusOr<std::vector<MotRow>> ReadMotFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::Error(InputErrorMessage(path, 0, "", "cannot open the file"));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return Status::Internal(InputErrorMessage(path, 0, "", "read failed"));
  return ParseMotText(text.str(), path);
}

std::string FormatMotRows(const std::vector<MotRow>& rows) {
  std::string out;
  for (const MotRow& r : rows) {
    out += std::to_string(r.frame);
    out += ',';
    out += std::to_string(r.id);
    for (double v : {r.x, r.y, r.w, r.h, r.conf, r.world_x, r.world_y, r.world_z}) {
      out += ',';
      AppendNumber(&out, v);
    }
    out += '\n';
  }
  return out;
}

}  // namespace uavtb::perception
