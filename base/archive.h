#pragma once

#include <concepts>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace footfall {

/// The allowed values of a number read from a scenario. An empty Range allows
/// every finite number; NaN and infinity are always rejected.
struct Range {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive{false};
  bool max_exclusive{false};

  bool Contains(double value) const;
  /// "> 0", ">= 1", "in [0, 1]", "in (0, 120]", or "any finite number".
  std::string Describe() const;
};
/// Range builders: Positive() is "> 0", Between(0, 1) is "in [0, 1]".
inline Range AtLeast(double min) {
  Range r;
  r.min = min;
  return r;
}
inline Range Positive() {
  Range r = AtLeast(0.0);
  r.min_exclusive = true;
  return r;
}
inline Range NonNegative() { return AtLeast(0.0); }
inline Range Between(double min, double max) {
  Range r = AtLeast(min);
  r.max = max;
  return r;
}
/// "in (min, max]".
inline Range AboveUpTo(double min, double max) {
  Range r = Between(min, max);
  r.min_exclusive = true;
  return r;
}

class Archive;

/// A plain YAML value kept as its text, with where it was written
/// ("FILE:LINE:COLUMN: KEY.PATH"), for values checked only later in another
/// context (a sweep's parameter values, applied as scenario overrides).
struct LocatedText {
  std::string text;
  std::string where;
};

/// A config struct that lists its fields once, for reading and writing YAML:
///
///   struct CrowdConfig {
///     double arrival_rate_per_min{17.0};  ///< ...
///     void Serialize(Archive& a) {
///       a.Visit("arrival_rate_per_min", &arrival_rate_per_min, NonNegative());
///     }
///   };
template <class T>
concept Serializable = requires(T t, Archive& a) { t.Serialize(a); };

/// One field list, two directions (STYLE.md, 2). When reading, every Visit looks
/// up its key in the current YAML mapping, converts and range-checks the value and
/// leaves the default in place when the key is absent; when a mapping has been
/// read, any key no Visit asked for is rejected as unknown (with the closest known
/// key as a suggestion). When writing, every Visit emits its current value, so the
/// written file is the complete, resolved configuration.
///
/// Every error is an InputError located at the offending value:
/// "FILE:LINE:COLUMN: KEY.PATH: VALUE ...; expected ...", or "--set KEY=VALUE: ..."
/// for values that came from a command-line override.
///
/// Not thread-safe; one Archive per file.
class Archive {
 public:
  /// Parses `file` and applies `overrides` ("dotted.key.path=yaml value", list
  /// elements by index: "sensors.0.pose.z_m=1.8") before anything is read.
  /// @throws InputError when the file is missing or is not valid YAML, or an
  /// override is malformed or addresses into a scalar.
  static Archive ForReading(const std::filesystem::path& file,
                            const std::vector<std::string>& overrides = {});
  /// Same, from YAML text; `name` stands in for the file name in messages and
  /// relative paths resolve against `base_dir`.
  static Archive ForReadingText(const std::string& yaml_text, const std::string& name,
                                const std::filesystem::path& base_dir,
                                const std::vector<std::string>& overrides = {});
  static Archive ForWriting();

  Archive(Archive&&) noexcept;
  Archive& operator=(Archive&&) noexcept;
  ~Archive();

  bool reading() const;

  void Visit(std::string_view key, double* value, const Range& range = {});
  void Visit(std::string_view key, int* value, const Range& range = {});
  void Visit(std::string_view key, std::uint64_t* value);
  void Visit(std::string_view key, bool* value);
  void Visit(std::string_view key, std::string* value);
  /// A list of numbers, each within `each`; `size` fixes the length when given.
  void Visit(std::string_view key, std::vector<double>* value, const Range& each = {},
             std::optional<std::size_t> size = std::nullopt);
  /// [x, y] and [x, y, z] in YAML.
  void Visit(std::string_view key, Eigen::Vector2d* value);
  void Visit(std::string_view key, Eigen::Vector3d* value);
  /// A list of [x, y] points, e.g. a polygon.
  void Visit(std::string_view key, std::vector<Eigen::Vector2d>* value);
  /// A list of plain values (numbers, text, truth values), kept as written.
  void Visit(std::string_view key, std::vector<LocatedText>* value);

  /// A string that must be one of `allowed`.
  void VisitChoice(std::string_view key, std::string* value,
                   const std::vector<std::string>& allowed);
  /// A file name. Reading resolves it against the folder of the YAML file and
  /// requires the file to exist; writing emits the resolved absolute path, so a
  /// written configuration runs from anywhere.
  void VisitPath(std::string_view key, std::filesystem::path* value);

  /// A nested mapping.
  template <Serializable T>
  void Visit(std::string_view key, T* value) {
    if (EnterMap(key)) {
      value->Serialize(*this);
      LeaveMap();
    }
  }
  /// A list of mappings. Reading replaces the default list when the key is present.
  template <Serializable T>
  void Visit(std::string_view key, std::vector<T>* value) {
    std::optional<std::size_t> n = EnterList(key, value->size());
    if (!n) return;
    if (reading()) value->assign(*n, T{});
    for (std::size_t i = 0; i < value->size(); ++i) {
      EnterListItem(i);
      (*value)[i].Serialize(*this);
      LeaveMap();
    }
    LeaveList();
  }

  /// A cross-field check: when reading and `condition` is false, throws an
  /// InputError located at the mapping being read ("FILE:L:C: crowd: MESSAGE").
  void Require(bool condition, const std::string& message);
  /// A cross-field check on numeric keys: as Require, but located at the
  /// first key's value and giving every key's value read, e.g.
  /// "FILE:L:C: tracker.r_out_m: r_out_m must exceed r_in_m (Eq. 5); got
  /// r_out_m 0.4, r_in_m 0.5".
  void Require(bool condition, const std::string& message,
               std::initializer_list<std::pair<std::string_view, double>> values);
  /// Throws the located error of Require at the value of `key` in the current
  /// mapping (or at the mapping, when the key is absent).
  [[noreturn]] void FailAt(std::string_view key, const std::string& message);
  /// Reading: whether the current mapping has `key` (for keys whose presence
  /// chooses between alternatives). Writing: false.
  bool Has(std::string_view key) const;
  /// "FILE:LINE:COLUMN: KEY.PATH" of `key`'s value in the current mapping (of the
  /// mapping, when the key is absent), for errors found after reading.
  std::string Where(std::string_view key) const;

  /// Reads the whole document into `root`. Reading only.
  template <Serializable T>
  void ReadRoot(T* root) {
    BeginRoot();
    root->Serialize(*this);
    EndRoot();
  }
  /// Writes `root` as the whole document and returns the YAML text. Writing only.
  template <Serializable T>
  std::string WriteRoot(T root) {
    BeginRoot();
    root.Serialize(*this);
    EndRoot();
    return Text();
  }

  /// The folder relative paths resolve against.
  const std::filesystem::path& base_dir() const;

 private:
  struct Impl;
  explicit Archive(std::unique_ptr<Impl> impl);

  bool EnterMap(std::string_view key);
  void LeaveMap();
  std::optional<std::size_t> EnterList(std::string_view key, std::size_t write_size);
  void EnterListItem(std::size_t index);
  void LeaveList();
  void BeginRoot();
  void EndRoot();
  std::string Text() const;

  std::unique_ptr<Impl> impl_;
};

/// Where some keys of a mapping were read, for errors found only after
/// reading (a crowd's edges against its network): a member of the mapping's
/// struct, filled by its Serialize, never written.
class KeyPlaces {
 public:
  /// Reading: remembers Archive::Where of each of `keys` in the current
  /// mapping. Writing: nothing.
  void Read(const Archive& a, std::initializer_list<std::string_view> keys);
  /// "FILE:LINE:COLUMN: KEY.PATH" of `key` as read, or `path` (its key path)
  /// for a value that was not read from a document.
  std::string Of(std::string_view key, const std::string& path) const;

 private:
  std::map<std::string, std::string, std::less<>> places_;
};

/// Reads `file` into a T, e.g. ReadYamlFile<Scenario>("hall.yaml", {"seed=3"}).
template <Serializable T>
T ReadYamlFile(const std::filesystem::path& file,
               const std::vector<std::string>& overrides = {}) {
  T value{};
  Archive::ForReading(file, overrides).ReadRoot(&value);
  return value;
}

/// Reads YAML text into a T (tests, small embedded documents).
template <Serializable T>
T ReadYamlText(const std::string& text, const std::string& name = "<text>",
               const std::vector<std::string>& overrides = {}) {
  T value{};
  Archive::ForReadingText(text, name, std::filesystem::current_path(), overrides)
      .ReadRoot(&value);
  return value;
}

/// The complete YAML text of `value`, every field written.
template <Serializable T>
std::string WriteYaml(const T& value) {
  return Archive::ForWriting().WriteRoot(value);
}

}  // namespace footfall
