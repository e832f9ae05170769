#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <vector>

#include "metrics/huge_page_allocator.h"

namespace footfall {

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

/// The rows of a table, stored column by column. Only the columns the file has
/// take memory (a million track rows of frame, id, line, t_s, x_m, y_m need 44 MB, not
/// the 120 MB of a million Detections, and the scorer's time went mostly into
/// faulting in fresh memory), and the scorer reads the few columns it compares
/// straight from their arrays.
///
/// A column is either empty (the file has no such column) or has one entry per
/// row; `frame`, `id` and `line` are always there. Reading a row (operator[],
/// iteration) assembles a Detection, with Detection's defaults for the columns
/// that are empty:
///
///   for (const Detection& d : table.rows) Use(d.frame, d.x_m);
///   const double x = table.rows.x_m[k];  // when table.has_world
struct DetectionRows {
  class Iterator {
   public:
    using iterator_category = std::input_iterator_tag;
    using value_type = Detection;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = Detection;

    Iterator(const DetectionRows* rows, std::size_t k) : rows_(rows), k_(k) {}
    Detection operator*() const { return (*rows_)[k_]; }
    Iterator& operator++() {
      ++k_;
      return *this;
    }
    friend bool operator==(const Iterator& a, const Iterator& b) { return a.k_ == b.k_; }
    friend bool operator!=(const Iterator& a, const Iterator& b) { return a.k_ != b.k_; }

   private:
    const DetectionRows* rows_;
    std::size_t k_;
  };

  std::size_t size() const { return frame.size(); }
  bool empty() const { return frame.empty(); }
  /// Row k. @pre k < size().
  Detection operator[](std::size_t k) const;
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size()}; }

  /// The columns besides frame, id and line that a table has.
  struct Columns {
    bool t_s{false};
    bool world{false};  ///< x_m and y_m.
    bool box{false};
    bool class_id{false};
    bool confidence{false};
    bool in_roi{false};
    bool returns{false};
    bool pixels{false};
    bool visibility{false};
  };
  /// Reserves room for `rows` rows in frame, id, line and `columns`.
  void Reserve(std::size_t rows, const Columns& columns);
  /// Appends `d`'s frame, id, line and `columns`.
  void Append(const Detection& d, const Columns& columns);
  /// Reorders every column: row k becomes the old row order[k].
  /// @pre `order` is a permutation of 0 .. size() - 1.
  void Permute(const std::vector<std::size_t>& order);

  RowVector<std::int64_t> frame;
  RowVector<std::int64_t> id;
  RowVector<int> line;
  RowVector<double> t_s;
  RowVector<double> x_m;
  RowVector<double> y_m;
  RowVector<ImageBox> box;
  RowVector<int> class_id;
  RowVector<double> confidence;
  RowVector<std::int8_t> in_roi;
  RowVector<std::int64_t> returns;
  RowVector<std::int64_t> pixels;
  RowVector<double> visibility;
};

}  // namespace footfall
