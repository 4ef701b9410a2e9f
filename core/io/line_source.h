#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace cicerone::io {

/// Reads a text file line by line, whether plain, gzip or bzip2 compressed. The format is chosen
/// by the first bytes of the file (1f 8b = gzip, "BZh" = bzip2), not by its name, so a renamed
/// or misnamed file still reads. Lines are handed out as views into an internal buffer, valid
/// until the next call.
class LineSource {
 public:
  enum class Format { kPlain, kGzip, kBzip2 };

  static Result<std::unique_ptr<LineSource>> open(const std::string& path);
  virtual ~LineSource() = default;

  /// The next line without its '\n' (a trailing '\r' is kept). `terminated` is false for a last
  /// line that ends without a newline. False at the end of the data or on a read error.
  bool next(std::string_view& line, bool& terminated);

  /// Empty unless reading stopped because the file is damaged or unreadable.
  const std::string& readError() const { return read_error_; }
  Format format() const { return format_; }

 protected:
  explicit LineSource(Format format) : format_(format) {}
  /// Reads up to `n` bytes into `dst`; 0 at the end; -1 on error (after calling setReadError).
  virtual long readSome(char* dst, std::size_t n) = 0;
  void setReadError(std::string message) { read_error_ = std::move(message); }

 private:
  bool fill();

  Format format_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0;  // first unread byte
  std::size_t end_ = 0;    // one past the last valid byte
  bool eof_ = false;
  std::string read_error_;
};

}  // namespace cicerone::io
