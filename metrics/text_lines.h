#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>
#include <vector>

namespace footfall {

/// The two sources of lines the table readers (metrics/detections.h) take: a text
/// in memory and a file read block by block. Both number lines from 1, split at
/// '\n', drop one '\r' before it, and yield a last line without '\n' when the text
/// does not end with one (so "a\nb" and "a\nb\n" are both two lines).

/// The lines of a text in memory; the text must outlive this.
class TextLines {
 public:
  explicit TextLines(std::string_view text) : text_(text) {}

  /// The next line (valid while the text is), or false at the end.
  bool Next(std::string_view* line);
  /// The number of the line last returned; 0 before the first.
  int number() const { return number_; }
  /// At least the number of lines still to come (one per '\n', plus one).
  std::size_t EstimateLines() const;
  /// Back to the first line.
  void Rewind();

 private:
  std::string_view text_;
  std::size_t pos_{0};
  int number_{0};
};

/// The lines of a file, read with read() into one buffer of kBlockBytes that is
/// reused (and grown only for a longer line). Why not mmap: mapping a 100 MB file
/// faults in 25 000 pages, which measured 0.12 s on the benchmark machine against
/// 0.03 s for reading it in blocks, and the block stays in cache while it is parsed.
class FileLines {
 public:
  static constexpr std::size_t kBlockBytes = std::size_t{1} << 18;

  /// Opens `path` and reads its first block.
  /// @throws InputError when the file cannot be opened or read, or is not a
  /// regular file.
  explicit FileLines(const std::filesystem::path& path);
  ~FileLines();
  FileLines(const FileLines&) = delete;
  FileLines& operator=(const FileLines&) = delete;

  /// The next line (valid until the next call), or false at the end.
  /// @throws InputError when reading fails.
  bool Next(std::string_view* line);
  int number() const { return number_; }
  /// The number of lines to expect, from the file size and the length of the
  /// lines of the first block (exact when the file fits in one block); meant for
  /// reserving, not a bound.
  std::size_t EstimateLines() const { return estimated_lines_; }
  /// Back to the first line.
  /// @throws InputError when reading fails.
  void Rewind();

 private:
  // Moves the unread rest of the buffer to its front and appends what read()
  // returns; sets eof_ at the end of the file.
  void Refill();

  std::filesystem::path path_;
  int fd_{-1};
  std::vector<char> buffer_;
  std::size_t pos_{0};  // first unread byte of buffer_
  std::size_t end_{0};  // end of the bytes read into buffer_
  bool eof_{false};
  int number_{0};
  std::size_t estimated_lines_{0};
};

}  // namespace footfall
