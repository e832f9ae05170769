#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

namespace footfall {

/// Ground-truth and track rows as the scorer reads them, and the readers for the
/// two file formats it accepts (docs/formats.md, docs/metrics.md):
///
/// - footfall CSV (`gt.csv`, `tracks.csv`): a header line; columns found by name.
///   Required: `frame`, `id`, and `x_m`, `y_m` (world plane) or `bb_left_px`,
///   `bb_top_px`, `bb_width_px`, `bb_height_px` (image boxes). Used when present:
///   `t_s`, `class`, `in_roi`, and the visibility columns `returns_SENSOR` and
///   `pixels_CAMERA`. Other columns are ignored.
/// - MOTChallenge text (`gt.txt`, tracker results): no header, one detection per
///   line: `frame, id, bb_left, bb_top, bb_width, bb_height, conf, x, y, z` for
///   results and MOT15 ground truth, `frame, id, bb_left, bb_top, bb_width,
///   bb_height, conf, class, visibility` for MOT16/17/20 ground truth. Fields are
///   separated by commas (spaces around them allowed) or by white space.
///
/// Every reader rejects, with an InputError naming file, line, value and what was
/// expected: a missing file or column, a wrong number of fields, a non-numeric or
/// non-finite (NaN, inf) number, a negative box size, and two rows for the same
/// (frame, id). Rows may come in any order; the table is sorted by (frame, id).

/// An axis-aligned image box, pixels, (left, top) corner plus size.
struct ImageBox {
  double left_px{0.0};
  double top_px{0.0};
  double width_px{0.0};
  double height_px{0.0};
};

/// One row: one object (ground truth) or one hypothesis (tracks) in one frame.
struct Detection {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  std::int64_t frame{0};
  std::int64_t id{0};
  double t_s{kNaN};  ///< NaN when the file has no `t_s`.
  double x_m{kNaN};  ///< World plane position; NaN when the file has none.
  double y_m{kNaN};
  ImageBox box;  ///< Valid when the table's has_box.
  int line{0};   ///< 1-based line in the file, for messages.

  // Ground-truth attributes (left at their defaults for tracks).
  /// Index into DetectionTable::class_names (CSV `class`), or the MOTChallenge
  /// class number; -1 when the file has no class.
  int class_id{-1};
  /// MOTChallenge `conf` column: for ground truth 0 marks a row to ignore.
  double confidence{1.0};
  int in_roi{-1};  ///< CSV `in_roi`: 1 inside, 0 outside, -1 no such column.
  /// Sums over the `returns_*` / `pixels_*` columns; -1 when there are none.
  std::int64_t returns{-1};
  std::int64_t pixels{-1};
  /// MOTChallenge ground truth's visibility ratio (field 9 of MOT16/17/20): the
  /// share of the box not occluded, in [0, 1]; NaN when the file has none.
  double visibility{kNaN};
};

enum class FileFormat {
  kFootfallCsv,
  kMotChallenge,
};

/// The rows of one file, sorted by (frame, id).
struct DetectionTable {
  std::string path;
  FileFormat format{FileFormat::kFootfallCsv};
  std::vector<Detection> rows;
  bool has_world{false};  ///< x_m, y_m are set.
  bool has_box{false};    ///< box is set.
  bool has_t{false};
  bool has_class{false};
  bool has_in_roi{false};
  bool has_visibility_ratio{false};  ///< MOTChallenge visibility (field 9).
  /// Names of the visibility columns found (`returns_lda1`, `pixels_cam0`, ...).
  std::vector<std::string> returns_columns;
  std::vector<std::string> pixels_columns;
  /// CSV class names; class_id indexes this.
  std::vector<std::string> class_names;
};

/// Which of the two roles a file plays; the MOTChallenge reader needs it (ground
/// truth and results have different columns) and messages name it.
enum class TableRole {
  kGroundTruth,
  kTracks,
};

/// Reads a footfall CSV file from `path`.
/// @throws InputError as described above.
DetectionTable ReadFootfallCsv(const std::filesystem::path& path, TableRole role);
/// Same, from the text of a file; `name` stands for the file in messages.
DetectionTable ParseFootfallCsv(std::string_view text, const std::string& name, TableRole role);

/// Reads a MOTChallenge text file. Frame and id must be integers (a trailing
/// ".0" is accepted, as the reference tools read them as floats); ground truth
/// needs at least 7 fields (conf), results at least 6. World positions are taken
/// from fields 8 and 9 (x, y) when every row has 10 fields (MOT15 3D).
/// @throws InputError as described above.
DetectionTable ReadMotChallenge(const std::filesystem::path& path, TableRole role);
DetectionTable ParseMotChallenge(std::string_view text, const std::string& name, TableRole role);

/// Decides the format from the first non-empty line: a line whose first field
/// is a number is MOTChallenge text, anything else a CSV header.
FileFormat DetectFormat(std::string_view text);

/// Reads `path` in `format`, or in the detected format when `format` is empty.
DetectionTable ReadDetections(const std::filesystem::path& path, TableRole role,
                              const FileFormat* format = nullptr);

}  // namespace footfall
