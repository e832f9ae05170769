#include "metrics/detections.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>

#include "base/input_error.h"
#include "metrics/text_lines.h"

namespace footfall {
namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// A byte loop: fields are a few characters long, too short for memchr to pay.
void SplitComma(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  const char* start = line.data();
  const char* const end = line.data() + line.size();
  for (const char* p = start; p != end; ++p) {
    if (*p != ',') continue;
    fields->push_back(Trim(std::string_view(start, static_cast<std::size_t>(p - start))));
    start = p + 1;
  }
  fields->push_back(Trim(std::string_view(start, static_cast<std::size_t>(end - start))));
}

void SplitWhitespace(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    fields->push_back(line.substr(i, j - i));
    i = j;
  }
}

bool IsBlank(std::string_view line) { return Trim(line).empty(); }

[[noreturn]] void Fail(const std::string& file, int line, const std::string& message) {
  throw InputError(Located(file, line, 0, message));
}

double ParseFinite(std::string_view field, const std::string& file, int line,
                   std::string_view column, std::string_view expected) {
  double value = 0.0;
  const char* first = field.data();
  const char* last = field.data() + field.size();
  if (!field.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (field.empty() || ec != std::errc() || ptr != last) {
    Fail(file, line,
         std::string(column) + ": '" + std::string(field) + "' is not a number; expected " +
             std::string(expected));
  }
  if (!std::isfinite(value)) {
    Fail(file, line,
         std::string(column) + ": '" + std::string(field) + "' is not a finite number; expected " +
             std::string(expected));
  }
  return value;
}

std::int64_t ParseInteger(std::string_view field, const std::string& file, int line,
                          std::string_view column, std::int64_t min, bool allow_point_zero) {
  std::int64_t value = 0;
  const char* first = field.data();
  const char* last = field.data() + field.size();
  if (!field.empty() && *first == '+') ++first;
  auto [ptr, ec] = std::from_chars(first, last, value);
  bool ok = !field.empty() && ec == std::errc() && ptr != first;
  if (ok && ptr != last && allow_point_zero) {
    // "12.0", "12.", "12.000": integers written as floats.
    if (*ptr == '.') {
      ++ptr;
      while (ptr != last && *ptr == '0') ++ptr;
    }
  }
  ok = ok && ptr == last;
  if (!ok) {
    Fail(file, line,
         std::string(column) + ": '" + std::string(field) + "' is not an integer; expected " +
             "an integer >= " + std::to_string(min));
  }
  if (value < min) {
    Fail(file, line,
         std::string(column) + ": " + std::string(field) + " is out of range; expected " +
             "an integer >= " + std::to_string(min));
  }
  return value;
}

// Sorts by (frame, id) unless already sorted, then rejects repeated pairs.
void SortAndCheckUnique(DetectionTable* table) {
  DetectionRows& rows = table->rows;
  auto before = [&](std::size_t a, std::size_t b) {
    return rows.frame[a] < rows.frame[b] ||
           (rows.frame[a] == rows.frame[b] && rows.id[a] < rows.id[b]);
  };
  bool sorted = true;
  for (std::size_t k = 1; k < rows.size() && sorted; ++k) sorted = !before(k, k - 1);
  if (!sorted) {
    std::vector<std::size_t> order(rows.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), before);
    rows.Permute(order);
  }
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows.frame[k - 1] == rows.frame[k] && rows.id[k - 1] == rows.id[k]) {
      const int later = std::max(rows.line[k - 1], rows.line[k]);
      const int earlier = std::min(rows.line[k - 1], rows.line[k]);
      Fail(table->path, later,
           "duplicate row for frame " + std::to_string(rows.frame[k]) + ", id " +
               std::to_string(rows.id[k]) + " (first at line " + std::to_string(earlier) +
               "); expected one row per (frame, id)");
    }
  }
}

std::string RoleName(TableRole role) {
  return role == TableRole::kGroundTruth ? "ground truth" : "tracks";
}

template <class Lines>
DetectionTable FootfallCsvFrom(Lines& lines, const std::string& name, TableRole role) {
  DetectionTable table;
  table.path = name;
  table.format = FileFormat::kFootfallCsv;
  std::string_view line;
  bool have_header = false;
  while (lines.Next(&line)) {
    if (!IsBlank(line)) {
      have_header = true;
      break;
    }
  }
  if (!have_header) {
    Fail(name, 0, "the file is empty; expected a CSV header line (frame,id,x_m,y_m,...)");
  }
  const int header_line = lines.number();
  // Copied: a file's lines live only until the next one is read.
  std::vector<std::string_view> header_fields;
  SplitComma(line, &header_fields);
  const std::vector<std::string> header(header_fields.begin(), header_fields.end());
  const int n_columns = static_cast<int>(header.size());
  auto find = [&](std::string_view column) {
    int found = -1;
    for (int k = 0; k < n_columns; ++k) {
      if (header[k] == column) {
        if (found >= 0) {
          Fail(name, header_line,
               "column '" + std::string(column) + "' appears twice; expected unique names");
        }
        found = k;
      }
    }
    return found;
  };
  std::string found_list;
  for (int k = 0; k < n_columns; ++k) {
    found_list += (k ? "," : "") + header[k];
  }
  auto require = [&](std::string_view column, std::string_view why) {
    const int k = find(column);
    if (k < 0) {
      Fail(name, header_line,
           "missing column '" + std::string(column) + "'; expected " + std::string(why) +
               " (header is: " + found_list + ")");
    }
    return k;
  };
  const int c_frame = require("frame", "frame and id columns");
  const int c_id = require("id", "frame and id columns");
  const int c_t = find("t_s");
  int c_x = find("x_m");
  int c_y = find("y_m");
  const int c_left = find("bb_left_px");
  int c_top = find("bb_top_px");
  int c_width = find("bb_width_px");
  int c_height = find("bb_height_px");
  const std::string position_why =
      "x_m and y_m (world plane) or bb_left_px, bb_top_px, bb_width_px and bb_height_px "
      "(image boxes)";
  if (c_x < 0 && c_y < 0 && c_left < 0 && c_top < 0 && c_width < 0 && c_height < 0) {
    require("x_m", position_why);
  }
  if (c_x >= 0 || c_y >= 0) {
    c_x = require("x_m", "x_m and y_m together");
    c_y = require("y_m", "x_m and y_m together");
  }
  if (c_left >= 0 || c_top >= 0 || c_width >= 0 || c_height >= 0) {
    const std::string why = "bb_left_px, bb_top_px, bb_width_px and bb_height_px together";
    require("bb_left_px", why);
    c_top = require("bb_top_px", why);
    c_width = require("bb_width_px", why);
    c_height = require("bb_height_px", why);
  }
  const bool is_gt = role == TableRole::kGroundTruth;
  const int c_class = is_gt ? find("class") : -1;
  const int c_roi = is_gt ? find("in_roi") : -1;
  std::vector<int> c_returns, c_pixels;
  if (is_gt) {
    for (int k = 0; k < n_columns; ++k) {
      if (header[k].starts_with("returns_")) {
        c_returns.push_back(k);
        table.returns_columns.emplace_back(header[k]);
      } else if (header[k].starts_with("pixels_")) {
        c_pixels.push_back(k);
        table.pixels_columns.emplace_back(header[k]);
      }
    }
  }
  table.has_world = c_x >= 0;
  table.has_box = c_left >= 0;
  table.has_t = c_t >= 0;
  table.has_class = c_class >= 0;
  table.has_in_roi = c_roi >= 0;
  DetectionRows::Columns columns;
  columns.t_s = table.has_t;
  columns.world = table.has_world;
  columns.box = table.has_box;
  columns.class_id = table.has_class;
  columns.in_roi = table.has_in_roi;
  columns.returns = !c_returns.empty();
  columns.pixels = !c_pixels.empty();

  const std::int64_t min_id = is_gt ? 1 : 0;
  std::vector<std::string_view> fields;
  fields.reserve(n_columns);
  table.rows.Reserve(lines.EstimateLines(), columns);
  while (lines.Next(&line)) {
    if (IsBlank(line)) continue;
    const int at = lines.number();
    SplitComma(line, &fields);
    if (static_cast<int>(fields.size()) != n_columns) {
      Fail(name, at,
           std::to_string(fields.size()) + " fields; expected " + std::to_string(n_columns) +
               " as in the header (line " + std::to_string(header_line) + ")");
    }
    Detection d;
    d.line = at;
    d.frame = ParseInteger(fields[c_frame], name, at, "frame", 0, false);
    d.id = ParseInteger(fields[c_id], name, at, "id", min_id, false);
    if (c_t >= 0) d.t_s = ParseFinite(fields[c_t], name, at, "t_s", "a finite time in seconds");
    if (c_x >= 0) {
      d.x_m = ParseFinite(fields[c_x], name, at, "x_m", "a finite number in metres");
      d.y_m = ParseFinite(fields[c_y], name, at, "y_m", "a finite number in metres");
    }
    if (c_left >= 0) {
      d.box.left_px = ParseFinite(fields[c_left], name, at, "bb_left_px", "a finite number");
      d.box.top_px = ParseFinite(fields[c_top], name, at, "bb_top_px", "a finite number");
      d.box.width_px = ParseFinite(fields[c_width], name, at, "bb_width_px", "a number >= 0");
      d.box.height_px = ParseFinite(fields[c_height], name, at, "bb_height_px", "a number >= 0");
      if (d.box.width_px < 0 || d.box.height_px < 0) {
        Fail(name, at,
             std::string(d.box.width_px < 0 ? "bb_width_px" : "bb_height_px") + ": " +
                 std::string(d.box.width_px < 0 ? fields[c_width] : fields[c_height]) +
                 " is out of range; expected a number >= 0");
      }
    }
    if (c_class >= 0) {
      const std::string_view cls = fields[c_class];
      if (cls.empty()) Fail(name, at, "class: empty; expected a class name such as person");
      auto it = std::find(table.class_names.begin(), table.class_names.end(), cls);
      if (it == table.class_names.end()) {
        table.class_names.emplace_back(cls);
        it = table.class_names.end() - 1;
      }
      d.class_id = static_cast<int>(it - table.class_names.begin());
    }
    if (c_roi >= 0) {
      const std::string_view v = fields[c_roi];
      if (v != "0" && v != "1") {
        Fail(name, at, "in_roi: '" + std::string(v) + "' is not 0 or 1; expected 0 or 1");
      }
      d.in_roi = v == "1" ? 1 : 0;
    }
    if (!c_returns.empty()) {
      d.returns = 0;
      for (int k : c_returns) d.returns += ParseInteger(fields[k], name, at, header[k], 0, false);
    }
    if (!c_pixels.empty()) {
      d.pixels = 0;
      for (int k : c_pixels) d.pixels += ParseInteger(fields[k], name, at, header[k], 0, false);
    }
    table.rows.Append(d, columns);
  }
  SortAndCheckUnique(&table);
  return table;
}

template <class Lines>
DetectionTable MotChallengeFrom(Lines& lines, const std::string& name, TableRole role) {
  DetectionTable table;
  table.path = name;
  table.format = FileFormat::kMotChallenge;
  table.has_box = true;
  const bool is_gt = role == TableRole::kGroundTruth;
  const std::size_t min_fields = is_gt ? 7 : 6;
  std::string_view line;
  std::vector<std::string_view> fields;
  std::size_t layout = 0;  // field count of the first row; every row must have it
  int layout_line = 0;
  DetectionRows::Columns columns;  // decided by the layout
  while (lines.Next(&line)) {
    if (IsBlank(line)) continue;
    const int at = lines.number();
    if (line.find(',') != std::string_view::npos) {
      SplitComma(line, &fields);
    } else {
      SplitWhitespace(line, &fields);
    }
    if (fields.size() < min_fields) {
      Fail(name, at,
           std::to_string(fields.size()) + " fields; expected at least " +
               std::to_string(min_fields) + " for MOTChallenge " + RoleName(role) +
               (is_gt ? " (frame, id, bb_left, bb_top, bb_width, bb_height, conf, ...)"
                      : " (frame, id, bb_left, bb_top, bb_width, bb_height, ...)"));
    }
    if (layout == 0) {
      layout = fields.size();
      layout_line = at;
      columns.box = true;
      columns.confidence = layout >= 7;
      columns.world = layout >= 10;
      columns.class_id = is_gt && layout >= 8 && layout < 10;
      columns.visibility = is_gt && layout == 9;
      table.rows.Reserve(lines.EstimateLines() + 1, columns);
    } else if (fields.size() != layout) {
      Fail(name, at,
           std::to_string(fields.size()) + " fields; expected " + std::to_string(layout) +
               " as on line " + std::to_string(layout_line));
    }
    Detection d;
    d.line = at;
    d.frame = ParseInteger(fields[0], name, at, "frame (field 1)", 0, true);
    d.id = ParseInteger(fields[1], name, at, "id (field 2)", 0, true);
    d.box.left_px = ParseFinite(fields[2], name, at, "bb_left (field 3)", "a finite number");
    d.box.top_px = ParseFinite(fields[3], name, at, "bb_top (field 4)", "a finite number");
    d.box.width_px = ParseFinite(fields[4], name, at, "bb_width (field 5)", "a number >= 0");
    d.box.height_px = ParseFinite(fields[5], name, at, "bb_height (field 6)", "a number >= 0");
    if (d.box.width_px < 0 || d.box.height_px < 0) {
      Fail(name, at,
           std::string(d.box.width_px < 0 ? "bb_width (field 5)" : "bb_height (field 6)") + ": " +
               std::string(d.box.width_px < 0 ? fields[4] : fields[5]) +
               " is out of range; expected a number >= 0");
    }
    if (fields.size() >= 7) {
      d.confidence = ParseFinite(fields[6], name, at, "conf (field 7)", "a finite number");
    }
    if (fields.size() >= 10) {
      d.x_m = ParseFinite(fields[7], name, at, "x (field 8)", "a finite number");
      d.y_m = ParseFinite(fields[8], name, at, "y (field 9)", "a finite number");
    } else if (is_gt && fields.size() >= 8) {
      d.class_id = static_cast<int>(ParseInteger(fields[7], name, at, "class (field 8)",
                                                 std::numeric_limits<int>::min(), true));
      if (fields.size() >= 9) {
        d.visibility = ParseFinite(fields[8], name, at, "visibility (field 9)", "a ratio in [0, 1]");
        if (d.visibility < 0 || d.visibility > 1) {
          Fail(name, at, "visibility (field 9): " + std::string(fields[8]) +
                             " is out of range; expected a ratio in [0, 1]");
        }
      }
    }
    table.rows.Append(d, columns);
  }
  table.has_world = columns.world;
  table.has_class = columns.class_id;
  table.has_visibility_ratio = columns.visibility;
  SortAndCheckUnique(&table);
  return table;
}

template <class Lines>
FileFormat FormatFrom(Lines& lines) {
  std::string_view line;
  while (lines.Next(&line)) {
    if (IsBlank(line)) continue;
    std::vector<std::string_view> fields;
    if (line.find(',') != std::string_view::npos) {
      SplitComma(line, &fields);
    } else {
      SplitWhitespace(line, &fields);
    }
    double value = 0.0;
    const std::string_view first = fields.empty() ? std::string_view() : fields[0];
    const auto [ptr, ec] = std::from_chars(first.data(), first.data() + first.size(), value);
    const bool numeric = !first.empty() && ec == std::errc() && ptr == first.data() + first.size();
    return numeric ? FileFormat::kMotChallenge : FileFormat::kFootfallCsv;
  }
  return FileFormat::kFootfallCsv;
}

}  // namespace

DetectionTable ParseFootfallCsv(std::string_view text, const std::string& name, TableRole role) {
  TextLines lines(text);
  return FootfallCsvFrom(lines, name, role);
}

DetectionTable ReadFootfallCsv(const std::filesystem::path& path, TableRole role) {
  FileLines lines(path);
  return FootfallCsvFrom(lines, path.string(), role);
}

DetectionTable ParseMotChallenge(std::string_view text, const std::string& name, TableRole role) {
  TextLines lines(text);
  return MotChallengeFrom(lines, name, role);
}

DetectionTable ReadMotChallenge(const std::filesystem::path& path, TableRole role) {
  FileLines lines(path);
  return MotChallengeFrom(lines, path.string(), role);
}

FileFormat DetectFormat(std::string_view text) {
  TextLines lines(text);
  return FormatFrom(lines);
}

DetectionTable ReadDetections(const std::filesystem::path& path, TableRole role,
                              const FileFormat* format) {
  FileLines lines(path);
  FileFormat chosen;
  if (format) {
    chosen = *format;
  } else {
    chosen = FormatFrom(lines);
    lines.Rewind();
  }
  if (chosen == FileFormat::kMotChallenge) return MotChallengeFrom(lines, path.string(), role);
  return FootfallCsvFrom(lines, path.string(), role);
}

}  // namespace footfall
