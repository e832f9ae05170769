#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "metrics/detection_rows.h"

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

enum class FileFormat {
  kFootfallCsv,
  kMotChallenge,
};

/// The rows of one file, sorted by (frame, id).
struct DetectionTable {
  std::string path;
  FileFormat format{FileFormat::kFootfallCsv};
  DetectionRows rows;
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
