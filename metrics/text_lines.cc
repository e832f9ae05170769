#include "metrics/text_lines.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>

#include "base/input_error.h"

namespace footfall {
namespace {

void DropCarriageReturn(std::string_view* line) {
  if (!line->empty() && line->back() == '\r') line->remove_suffix(1);
}

[[noreturn]] void FailToRead(const std::filesystem::path& path, int error) {
  throw InputError(path.string() + ": cannot read (" + std::strerror(error) +
                   "); expected a readable file");
}

}  // namespace

bool TextLines::Next(std::string_view* line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', pos_);
  const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
  *line = text_.substr(pos_, stop - pos_);
  DropCarriageReturn(line);
  pos_ = stop + 1;
  ++number_;
  return true;
}

std::size_t TextLines::EstimateLines() const {
  const std::string_view rest = text_.substr(std::min(pos_, text_.size()));
  return static_cast<std::size_t>(std::count(rest.begin(), rest.end(), '\n')) + 1;
}

void TextLines::Rewind() {
  pos_ = 0;
  number_ = 0;
}

FileLines::FileLines(const std::filesystem::path& path) : path_(path), buffer_(kBlockBytes) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    throw InputError(path.string() + ": cannot open for reading (" + std::strerror(errno) +
                     "); expected a readable file");
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw InputError(path.string() + ": not a regular file; expected a readable file");
  }
  try {
    Refill();
  } catch (...) {
    ::close(fd_);
    throw;
  }
  const std::size_t newlines = static_cast<std::size_t>(
      std::count(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(end_), '\n'));
  if (end_ >= static_cast<std::size_t>(st.st_size) || newlines == 0) {
    estimated_lines_ = newlines + 1;  // the whole file, or no line length to go by
  } else {
    // One eighth more than the first block's line length predicts: rows that run
    // longer later cost the reserve some unused address space; shorter ones, a
    // reallocation.
    const double per_byte = static_cast<double>(newlines) / static_cast<double>(end_);
    estimated_lines_ =
        static_cast<std::size_t>(1.125 * per_byte * static_cast<double>(st.st_size)) + 1;
  }
}

FileLines::~FileLines() { ::close(fd_); }

void FileLines::Refill() {
  std::memmove(buffer_.data(), buffer_.data() + pos_, end_ - pos_);
  end_ -= pos_;
  pos_ = 0;
  if (end_ == buffer_.size()) buffer_.resize(2 * buffer_.size());
  while (true) {
    const ssize_t got = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) FailToRead(path_, errno);
    if (got == 0) eof_ = true;
    end_ += static_cast<std::size_t>(got);
    return;
  }
}

bool FileLines::Next(std::string_view* line) {
  std::size_t searched = 0;  // bytes after pos_ known to hold no '\n'
  while (true) {
    const char* begin = buffer_.data() + pos_;
    const std::size_t available = end_ - pos_;
    const void* newline = std::memchr(begin + searched, '\n', available - searched);
    if (newline != nullptr || (eof_ && available > 0)) {
      const std::size_t length =
          newline ? static_cast<std::size_t>(static_cast<const char*>(newline) - begin) : available;
      *line = std::string_view(begin, length);
      DropCarriageReturn(line);
      pos_ += newline ? length + 1 : length;
      ++number_;
      return true;
    }
    if (eof_) return false;
    searched = available;
    Refill();
  }
}

void FileLines::Rewind() {
  if (::lseek(fd_, 0, SEEK_SET) < 0) FailToRead(path_, errno);
  pos_ = 0;
  end_ = 0;
  eof_ = false;
  number_ = 0;
  Refill();
}

}  // namespace footfall
