#include "base/archive.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "base/check.h"
#include "base/input_error.h"
#include "base/number_text.h"

namespace footfall {

bool Range::Contains(double value) const {
  if (!std::isfinite(value)) return false;
  if (min && (min_exclusive ? value <= *min : value < *min)) return false;
  if (max && (max_exclusive ? value >= *max : value > *max)) return false;
  return true;
}

namespace {

std::string FormatNumber(double value) { return ShortestText(value); }

// Levenshtein distance, for "did you mean" suggestions on mistyped keys.
std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1,
                         diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string Child(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string Quote(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

}  // namespace

std::string Range::Describe() const {
  if (min && max) {
    return "in " + std::string(min_exclusive ? "(" : "[") + FormatNumber(*min) + ", " +
           FormatNumber(*max) + (max_exclusive ? ")" : "]");
  }
  if (min) return std::string(min_exclusive ? "> " : ">= ") + FormatNumber(*min);
  if (max) return std::string(max_exclusive ? "< " : "<= ") + FormatNumber(*max);
  return "any finite number";
}

struct Archive::Impl {
  enum class Kind { kMap, kList };
  struct Frame {
    YAML::Node node;
    std::string path;  // dotted, as --set takes it: "sensors.0.pose"
    std::string key;   // writing: the key under which the parent stores this frame
    Kind kind{Kind::kMap};
    std::vector<std::string> visited;  // reading: keys asked for, in order
  };
  struct Override {
    std::string path;
    std::string text;  // "--set PATH=VALUE" as given
  };

  bool reading{true};
  std::string file;
  std::filesystem::path base_dir;
  YAML::Node document;
  std::vector<Override> overrides;
  std::vector<Frame> frames;

  Frame& top() { return frames.back(); }

  // The location of `node` at `path`: an override that set it or one of its
  // parents, else FILE:LINE:COLUMN of the node.
  std::string Where(const YAML::Node& node, const std::string& path) const {
    for (const Override& o : overrides) {
      if (path == o.path || path.starts_with(o.path + ".")) return o.text;
    }
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return file;
    return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }

  // Writing: `items` as a one-line list [a, b, c] under `key`.
  void WriteFlowList(std::string_view key, const std::vector<std::string>& items) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const std::string& item : items) list.push_back(item);
    list.SetStyle(YAML::EmitterStyle::Flow);
    top().node[std::string(key)] = list;
  }

  // Where a key at `path` was written: also an override below it, which
  // created the key (--set tracker.typo.x=1 creates 'typo').
  std::string WhereKey(const YAML::Node& node, const std::string& path) const {
    for (const Override& o : overrides) {
      if (o.path.starts_with(path + ".")) return o.text;
    }
    return Where(node, path);
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const {
    throw InputError(Where(node, path) + ": " + (path.empty() ? "" : path + ": ") +
                     message);
  }

  // Reading: the value of `key` in the current mapping, or an undefined node.
  YAML::Node Lookup(std::string_view key) {
    Frame& frame = top();
    frame.visited.emplace_back(key);
    // Through a const node: a non-const operator[] would insert the key.
    const YAML::Node& map = frame.node;
    return map.IsMap() ? map[std::string(key)] : YAML::Node();
  }

  void CheckUnknownKeys(const Frame& frame) const {
    if (!frame.node.IsMap()) return;
    for (auto it = frame.node.begin(); it != frame.node.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (std::find(frame.visited.begin(), frame.visited.end(), key) !=
          frame.visited.end()) {
        continue;
      }
      std::string message = "unknown key '" + key + "'";
      std::string best;
      std::size_t best_distance = std::max<std::size_t>(2, key.size() / 3) + 1;
      for (const std::string& known : frame.visited) {
        std::size_t d = EditDistance(key, known);
        if (d < best_distance) best_distance = d, best = known;
      }
      std::vector<std::string> known = frame.visited;
      std::sort(known.begin(), known.end());
      known.erase(std::unique(known.begin(), known.end()), known.end());
      if (known.empty()) {
        message += "; this mapping takes no keys";
      } else if (!best.empty()) {
        message += "; did you mean '" + best + "'? Expected one of: " + Join(known);
      } else {
        message += "; expected one of: " + Join(known);
      }
      throw InputError(WhereKey(it->first, Child(frame.path, key)) + ": " +
                       (frame.path.empty() ? "" : frame.path + ": ") + message);
    }
  }

  void ApplyOverride(const std::string& text) {
    const std::string shown = "--set " + text;
    const std::size_t eq = text.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(shown + ": expected KEY.PATH=VALUE, e.g. duration_s=60");
    }
    const std::string path = text.substr(0, eq);
    YAML::Node value;
    try {
      value = YAML::Load(text.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw InputError(shown + ": the value is not valid YAML: " + e.msg);
    }
    std::vector<std::string> parts;
    std::stringstream stream(path);
    for (std::string part; std::getline(stream, part, '.');) {
      if (part.empty()) throw InputError(shown + ": empty key in '" + path + "'");
      parts.push_back(part);
    }
    // yaml-cpp nodes are handles into the document: `node[key] = value` writes
    // into it, while rebinding the handle needs reset() (operator= would
    // overwrite the node it points at).
    YAML::Node node;
    node.reset(document);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const bool last = i + 1 == parts.size();
      const std::string& part = parts[i];
      if (node.IsSequence()) {
        std::size_t index = 0;
        auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), index);
        if (error != std::errc() || end != part.data() + part.size() ||
            index >= node.size()) {
          throw InputError(shown + ": '" + part + "' is not an index of that list; expected 0 to " +
                           std::to_string(node.size()) + " - 1");
        }
        if (last) {
          node[index] = value;
        } else {
          YAML::Node next = node[index];
          node.reset(next);
        }
      } else if (node.IsMap() || node.IsNull() || !node.IsDefined()) {
        if (last) {
          node[part] = value;
        } else {
          if (!node[part].IsDefined() || node[part].IsNull()) node[part] = YAML::Node(YAML::NodeType::Map);
          YAML::Node next = node[part];
          node.reset(next);
        }
      } else {
        throw InputError(shown + ": '" + part + "' addresses into a plain value; expected a mapping or list there");
      }
    }
    overrides.push_back({path, shown});
  }
};

Archive::Archive(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Archive::Archive(Archive&&) noexcept = default;
Archive& Archive::operator=(Archive&&) noexcept = default;
Archive::~Archive() = default;

Archive Archive::ForReading(const std::filesystem::path& file,
                            const std::vector<std::string>& overrides) {
  if (!std::filesystem::is_regular_file(file)) {
    throw InputError(file.string() + ": no such file; expected a scenario YAML file");
  }
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return ForReadingText(text.str(), file.string(),
                        std::filesystem::absolute(file).parent_path(), overrides);
}

Archive Archive::ForReadingText(const std::string& yaml_text, const std::string& name,
                                const std::filesystem::path& base_dir,
                                const std::vector<std::string>& overrides) {
  auto impl = std::make_unique<Impl>();
  impl->reading = true;
  impl->file = name;
  impl->base_dir = base_dir;
  try {
    impl->document = YAML::Load(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw InputError(Located(name, e.mark.line + 1, e.mark.column + 1,
                             "not valid YAML: " + e.msg));
  }
  if (impl->document.IsNull()) impl->document = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) impl->ApplyOverride(o);
  return Archive(std::move(impl));
}

Archive Archive::ForWriting() {
  auto impl = std::make_unique<Impl>();
  impl->reading = false;
  impl->file = "<written>";
  return Archive(std::move(impl));
}

bool Archive::reading() const { return impl_->reading; }
const std::filesystem::path& Archive::base_dir() const { return impl_->base_dir; }

void Archive::BeginRoot() {
  if (impl_->reading) {
    if (!impl_->document.IsMap()) {
      impl_->Fail(impl_->document, "", "expected a mapping of keys at the top, got " +
                                           Quote(impl_->document));
    }
    impl_->frames.push_back({impl_->document, "", "", Impl::Kind::kMap, {}});
  } else {
    impl_->frames.push_back({YAML::Node(YAML::NodeType::Map), "", "", Impl::Kind::kMap, {}});
  }
}

void Archive::EndRoot() {
  if (impl_->reading) impl_->CheckUnknownKeys(impl_->top());
  impl_->document = impl_->top().node;
  impl_->frames.pop_back();
}

std::string Archive::Text() const {
  YAML::Emitter out;
  out << impl_->document;
  return std::string(out.c_str()) + "\n";
}

bool Archive::EnterMap(std::string_view key) {
  const std::string path = Child(impl_->top().path, key);
  if (!impl_->reading) {
    impl_->frames.push_back({YAML::Node(YAML::NodeType::Map), path, std::string(key),
                             Impl::Kind::kMap, {}});
    return true;
  }
  YAML::Node node = impl_->Lookup(key);
  if (!node.IsDefined()) return false;
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Map);  // "key:" alone: defaults
  if (!node.IsMap()) impl_->Fail(node, path, "expected a mapping of keys, got " + Quote(node));
  impl_->frames.push_back({node, path, std::string(key), Impl::Kind::kMap, {}});
  return true;
}

void Archive::LeaveMap() {
  Impl::Frame frame = std::move(impl_->top());
  impl_->frames.pop_back();
  if (impl_->reading) {
    impl_->CheckUnknownKeys(frame);
    return;
  }
  Impl::Frame& parent = impl_->top();
  if (parent.kind == Impl::Kind::kList) {
    parent.node.push_back(frame.node);
  } else {
    parent.node[frame.key] = frame.node;
  }
}

std::optional<std::size_t> Archive::EnterList(std::string_view key, std::size_t write_size) {
  const std::string path = Child(impl_->top().path, key);
  if (!impl_->reading) {
    impl_->frames.push_back({YAML::Node(YAML::NodeType::Sequence), path, std::string(key),
                             Impl::Kind::kList, {}});
    return write_size;
  }
  YAML::Node node = impl_->Lookup(key);
  if (!node.IsDefined()) return std::nullopt;
  if (node.IsNull()) node = YAML::Node(YAML::NodeType::Sequence);
  if (!node.IsSequence()) impl_->Fail(node, path, "expected a list, got " + Quote(node));
  impl_->frames.push_back({node, path, std::string(key), Impl::Kind::kList, {}});
  return node.size();
}

void Archive::EnterListItem(std::size_t index) {
  Impl::Frame& list = impl_->top();
  const std::string path = list.path + "." + std::to_string(index);
  if (!impl_->reading) {
    impl_->frames.push_back({YAML::Node(YAML::NodeType::Map), path, "", Impl::Kind::kMap, {}});
    return;
  }
  YAML::Node node = list.node[index];
  if (!node.IsMap()) impl_->Fail(node, path, "expected a mapping of keys, got " + Quote(node));
  impl_->frames.push_back({node, path, "", Impl::Kind::kMap, {}});
}

void Archive::LeaveList() {
  Impl::Frame frame = std::move(impl_->top());
  impl_->frames.pop_back();
  if (!impl_->reading) impl_->top().node[frame.key] = frame.node;
}

namespace {

template <class Number>
bool ParseWhole(const std::string& text, Number* value) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  auto [stop, error] = std::from_chars(begin, end, *value);
  return error == std::errc() && stop == end && begin != end;
}

}  // namespace

void Archive::Visit(std::string_view key, double* value, const Range& range) {
  Impl& s = *impl_;
  if (!s.reading) {
    s.top().node[std::string(key)] = FormatNumber(*value);
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = Child(s.top().path, key);
  double parsed = 0.0;
  if (!node.IsScalar() || !ParseWhole(node.Scalar(), &parsed) || !std::isfinite(parsed)) {
    s.Fail(node, path, Quote(node) + " is not a number; expected a number " + range.Describe());
  }
  if (!range.Contains(parsed)) {
    s.Fail(node, path, node.Scalar() + " is out of range; expected " + range.Describe());
  }
  *value = parsed;
}

void Archive::Visit(std::string_view key, int* value, const Range& range) {
  Impl& s = *impl_;
  if (!s.reading) {
    s.top().node[std::string(key)] = *value;
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = Child(s.top().path, key);
  int parsed = 0;
  if (!node.IsScalar() || !ParseWhole(node.Scalar(), &parsed)) {
    s.Fail(node, path, Quote(node) + " is not a whole number; expected a whole number " +
                           range.Describe());
  }
  if (!range.Contains(parsed)) {
    s.Fail(node, path, node.Scalar() + " is out of range; expected " + range.Describe());
  }
  *value = parsed;
}

void Archive::Visit(std::string_view key, std::uint64_t* value) {
  Impl& s = *impl_;
  if (!s.reading) {
    s.top().node[std::string(key)] = std::to_string(*value);
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  if (!node.IsScalar() || !ParseWhole(node.Scalar(), value)) {
    s.Fail(node, Child(s.top().path, key),
           Quote(node) + " is not a whole number; expected a whole number in [0, 2^64)");
  }
}

void Archive::Visit(std::string_view key, bool* value) {
  Impl& s = *impl_;
  if (!s.reading) {
    s.top().node[std::string(key)] = *value ? "true" : "false";
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  if (node.IsScalar() && (node.Scalar() == "true" || node.Scalar() == "false")) {
    *value = node.Scalar() == "true";
    return;
  }
  s.Fail(node, Child(s.top().path, key), Quote(node) + " is not a truth value; expected true or false");
}

void Archive::Visit(std::string_view key, std::string* value) {
  Impl& s = *impl_;
  if (!s.reading) {
    s.top().node[std::string(key)] = *value;
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  if (!node.IsScalar()) s.Fail(node, Child(s.top().path, key), "expected text, got " + Quote(node));
  *value = node.Scalar();
}

void Archive::Visit(std::string_view key, std::vector<double>* value, const Range& each,
                    std::optional<std::size_t> size) {
  Impl& s = *impl_;
  if (!s.reading) {
    std::vector<std::string> items;
    for (double v : *value) items.push_back(FormatNumber(v));
    s.WriteFlowList(key, items);
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = Child(s.top().path, key);
  const std::string expected =
      (size ? "a list of " + std::to_string(*size) + " numbers" : std::string("a list of numbers")) +
      " " + each.Describe();
  if (!node.IsSequence() || (size && node.size() != *size)) {
    s.Fail(node, path, "got " + Quote(node) +
                           (node.IsSequence() ? " of " + std::to_string(node.size()) : "") +
                           "; expected " + expected);
  }
  std::vector<double> parsed;
  for (std::size_t i = 0; i < node.size(); ++i) {
    double v = 0.0;
    const YAML::Node item = node[i];
    if (!item.IsScalar() || !ParseWhole(item.Scalar(), &v) || !each.Contains(v)) {
      s.Fail(item, path + "." + std::to_string(i), Quote(item) + " is not valid; expected " + expected);
    }
    parsed.push_back(v);
  }
  *value = std::move(parsed);
}

void Archive::Visit(std::string_view key, Eigen::Vector2d* value) {
  std::vector<double> v{value->x(), value->y()};
  Visit(key, &v, Range{}, 2);
  *value = {v[0], v[1]};
}

void Archive::Visit(std::string_view key, Eigen::Vector3d* value) {
  std::vector<double> v{value->x(), value->y(), value->z()};
  Visit(key, &v, Range{}, 3);
  *value = {v[0], v[1], v[2]};
}

void Archive::Visit(std::string_view key, std::vector<Eigen::Vector2d>* value) {
  Impl& s = *impl_;
  if (!s.reading) {
    YAML::Node list(YAML::NodeType::Sequence);
    for (const Eigen::Vector2d& p : *value) {
      YAML::Node point(YAML::NodeType::Sequence);
      point.push_back(FormatNumber(p.x()));
      point.push_back(FormatNumber(p.y()));
      point.SetStyle(YAML::EmitterStyle::Flow);
      list.push_back(point);
    }
    s.top().node[std::string(key)] = list;
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = Child(s.top().path, key);
  if (!node.IsSequence()) s.Fail(node, path, "got " + Quote(node) + "; expected a list of [x, y] points");
  std::vector<Eigen::Vector2d> parsed;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    double x = 0.0, y = 0.0;
    if (!item.IsSequence() || item.size() != 2 || !item[0].IsScalar() || !item[1].IsScalar() ||
        !ParseWhole(item[0].Scalar(), &x) || !ParseWhole(item[1].Scalar(), &y) ||
        !std::isfinite(x) || !std::isfinite(y)) {
      s.Fail(item, path + "." + std::to_string(i), "got " + Quote(item) + "; expected a point [x, y] of two numbers");
    }
    parsed.emplace_back(x, y);
  }
  *value = std::move(parsed);
}

void Archive::Visit(std::string_view key, std::vector<LocatedText>* value) {
  Impl& s = *impl_;
  if (!s.reading) {
    std::vector<std::string> items;
    for (const LocatedText& v : *value) items.push_back(v.text);
    s.WriteFlowList(key, items);
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = Child(s.top().path, key);
  if (!node.IsSequence()) s.Fail(node, path, "got " + Quote(node) + "; expected a list of values");
  std::vector<LocatedText> parsed;
  for (std::size_t i = 0; i < node.size(); ++i) {
    const YAML::Node item = node[i];
    const std::string item_path = path + "." + std::to_string(i);
    if (!item.IsScalar()) {
      s.Fail(item, item_path, "got " + Quote(item) + "; expected a plain value (number, text, true/false)");
    }
    parsed.push_back({item.Scalar(), s.Where(item, item_path) + ": " + item_path});
  }
  *value = std::move(parsed);
}

void Archive::VisitChoice(std::string_view key, std::string* value,
                          const std::vector<std::string>& allowed) {
  Impl& s = *impl_;
  if (!s.reading) {
    s.top().node[std::string(key)] = *value;
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  if (!node.IsScalar() ||
      std::find(allowed.begin(), allowed.end(), node.Scalar()) == allowed.end()) {
    s.Fail(node, Child(s.top().path, key), Quote(node) + " is not a choice; expected one of: " + Join(allowed));
  }
  *value = node.Scalar();
}

void Archive::VisitPath(std::string_view key, std::filesystem::path* value) {
  Impl& s = *impl_;
  if (!s.reading) {
    s.top().node[std::string(key)] = value->string();
    return;
  }
  YAML::Node node = s.Lookup(key);
  if (!node.IsDefined()) return;
  const std::string path = Child(s.top().path, key);
  if (!node.IsScalar() || node.Scalar().empty()) {
    s.Fail(node, path, "got " + Quote(node) + "; expected a file name");
  }
  std::filesystem::path resolved = node.Scalar();
  if (resolved.is_relative()) resolved = s.base_dir / resolved;
  resolved = resolved.lexically_normal();
  if (!std::filesystem::is_regular_file(resolved)) {
    s.Fail(node, path, "file '" + node.Scalar() + "' does not exist (looked for " +
                           resolved.string() + "); expected an existing file");
  }
  *value = resolved;
}

void Archive::Require(bool condition, const std::string& message) {
  if (condition || !impl_->reading) return;
  impl_->Fail(impl_->top().node, impl_->top().path, message);
}

void Archive::Require(bool condition, const std::string& message,
                      std::initializer_list<std::pair<std::string_view, double>> values) {
  if (condition || !impl_->reading) return;
  FOOTFALL_CHECK(values.size() > 0);
  std::string got;
  for (const auto& [key, value] : values) {
    got += (got.empty() ? "; got " : ", ") + std::string(key) + " " + ShortestText(value);
  }
  FailAt(values.begin()->first, message + got);
}

bool Archive::Has(std::string_view key) const {
  if (!impl_->reading) return false;
  const YAML::Node& map = impl_->frames.back().node;
  return map.IsMap() && map[std::string(key)].IsDefined();
}

std::string Archive::Where(std::string_view key) const {
  const Impl::Frame& frame = impl_->frames.back();
  const YAML::Node& map = frame.node;
  const YAML::Node node = map.IsMap() ? map[std::string(key)] : YAML::Node();
  if (!node.IsDefined()) return impl_->Where(frame.node, frame.path) + ": " + frame.path;
  const std::string path = Child(frame.path, key);
  return impl_->Where(node, path) + ": " + path;
}

void KeyPlaces::Read(const Archive& a, std::initializer_list<std::string_view> keys) {
  if (!a.reading()) return;
  // An absent key (its default) is placed at its mapping: "FILE:L:C: MAP.KEY".
  for (std::string_view key : keys) {
    std::string where = a.Where(key);
    if (!a.Has(key)) where += (where.ends_with(": ") ? "" : ".") + std::string(key);
    places_.insert_or_assign(std::string(key), std::move(where));
  }
}

std::string KeyPlaces::Of(std::string_view key, const std::string& path) const {
  const auto it = places_.find(key);
  return it == places_.end() ? path : it->second;
}

void Archive::FailAt(std::string_view key, const std::string& message) {
  Impl::Frame& frame = impl_->top();
  const YAML::Node& map = frame.node;
  const YAML::Node node = map.IsMap() ? map[std::string(key)] : YAML::Node();
  if (node.IsDefined()) impl_->Fail(node, Child(frame.path, key), message);
  impl_->Fail(frame.node, frame.path, message);
}

}  // namespace footfall
