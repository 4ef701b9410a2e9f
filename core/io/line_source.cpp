#include "core/io/line_source.h"

#include <bzlib.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace cicerone::io {
namespace {

// Big enough that a whole-log read costs few system calls, small enough to stay in cache.
constexpr std::size_t kChunkSize = 1 << 20;
constexpr std::size_t kBzip2Request = 64 * 1024;

std::string inQuotes(const std::string& path) { return "'" + path + "'"; }

class PlainLineSource : public LineSource {
 public:
  PlainLineSource(std::FILE* file, std::string path)
      : LineSource(Format::kPlain), file_(file), path_(std::move(path)) {}
  ~PlainLineSource() override { std::fclose(file_); }

 protected:
  long readSome(char* dst, std::size_t n) override {
    const std::size_t got = std::fread(dst, 1, n, file_);
    if (got == 0 && std::ferror(file_)) {
      setReadError("read error in " + inQuotes(path_) + ": " + std::strerror(errno));
      return -1;
    }
    return long(got);
  }

 private:
  std::FILE* file_;
  std::string path_;
};

class GzipLineSource : public LineSource {
 public:
  GzipLineSource(gzFile file, std::string path)
      : LineSource(Format::kGzip), file_(file), path_(std::move(path)) {
    gzbuffer(file_, 256 * 1024);
  }
  ~GzipLineSource() override { gzclose(file_); }

 protected:
  long readSome(char* dst, std::size_t n) override {
    if (n > std::size_t(INT_MAX)) n = std::size_t(INT_MAX);
    const int got = gzread(file_, dst, unsigned(n));
    int errnum = Z_OK;
    const char* text = gzerror(file_, &errnum);
    if (got < 0 || (got == 0 && errnum != Z_OK)) {
      // zlib reports a cut-off file as Z_BUF_ERROR once all complete data has been returned.
      setReadError(errnum == Z_BUF_ERROR
                       ? "unexpected end of compressed data in " + inQuotes(path_) + " (truncated .gz)"
                       : "gzip error in " + inQuotes(path_) + ": " + (text ? text : "unknown"));
      return -1;
    }
    return got;
  }

 private:
  gzFile file_;
  std::string path_;
};

class Bzip2LineSource : public LineSource {
 public:
  Bzip2LineSource(std::FILE* file, std::string path)
      : LineSource(Format::kBzip2), file_(file), path_(std::move(path)) {}
  ~Bzip2LineSource() override {
    if (bz_) {
      int err = BZ_OK;
      BZ2_bzReadClose(&err, bz_);
    }
    std::fclose(file_);
  }

  bool start() {
    int err = BZ_OK;
    bz_ = BZ2_bzReadOpen(&err, file_, 0, 0, nullptr, 0);
    if (err != BZ_OK) {
      bz_ = nullptr;
      return false;
    }
    return true;
  }

 protected:
  long readSome(char* dst, std::size_t n) override {
    // Small requests: on a damaged stream libbz2 drops what the failing call had decoded.
    n = std::min<std::size_t>(n, kBzip2Request);
    for (;;) {
      if (!bz_) return 0;
      int err = BZ_OK;
      const int got = BZ2_bzRead(&err, bz_, dst, int(n));
      if (err == BZ_OK) return got;
      if (err == BZ_STREAM_END) {
        // Parallel compressors (pbzip2, lbzip2) write several streams back to back: go on
        // with the next one, seeded with the bytes the library had already read ahead.
        if (!nextStream() && got == 0) return 0;
        if (got > 0) return got;
        continue;
      }
      if (err == BZ_DATA_ERROR_MAGIC && streams_done_ > 0) {
        closeStream();  // trailing bytes that are not bzip2: ignored, as bzip2 -d does
        return got > 0 ? got : 0;
      }
      setReadError(err == BZ_UNEXPECTED_EOF
                       ? "unexpected end of compressed data in " + inQuotes(path_) + " (truncated .bz2)"
                       : "bzip2 error " + std::to_string(err) + " in " + inQuotes(path_) +
                             " (damaged .bz2)");
      closeStream();
      return -1;
    }
  }

 private:
  void closeStream() {
    int err = BZ_OK;
    BZ2_bzReadClose(&err, bz_);
    bz_ = nullptr;
  }

  bool nextStream() {
    ++streams_done_;
    int err = BZ_OK;
    void* unused = nullptr;
    int unused_count = 0;
    BZ2_bzReadGetUnused(&err, bz_, &unused, &unused_count);
    leftover_.assign(static_cast<char*>(unused), static_cast<char*>(unused) + unused_count);
    closeStream();
    if (leftover_.empty()) {
      const int c = std::fgetc(file_);
      if (c == EOF) return false;
      std::ungetc(c, file_);
    }
    bz_ = BZ2_bzReadOpen(&err, file_, 0, 0, leftover_.data(), int(leftover_.size()));
    if (err != BZ_OK) {
      bz_ = nullptr;
      return false;
    }
    return true;
  }

  std::FILE* file_;
  std::string path_;
  BZFILE* bz_ = nullptr;
  std::vector<char> leftover_;
  int streams_done_ = 0;
};

}  // namespace

Result<std::unique_ptr<LineSource>> LineSource::open(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return Error{"cannot open " + inQuotes(path) + ": it is a directory"};
  }
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return Error{"cannot open " + inQuotes(path) + ": " + std::strerror(errno)};
  unsigned char magic[3] = {0, 0, 0};
  const std::size_t got = std::fread(magic, 1, sizeof magic, file);
  std::rewind(file);
  if (got >= 2 && magic[0] == 0x1f && magic[1] == 0x8b) {
    std::fclose(file);
    gzFile gz = gzopen(path.c_str(), "rb");
    if (!gz) return Error{"cannot open " + inQuotes(path) + " as gzip: " + std::strerror(errno)};
    return std::unique_ptr<LineSource>(new GzipLineSource(gz, path));
  }
  if (got == 3 && magic[0] == 'B' && magic[1] == 'Z' && magic[2] == 'h') {
    auto source = std::make_unique<Bzip2LineSource>(file, path);
    if (!source->start()) return Error{"cannot open " + inQuotes(path) + " as bzip2"};
    return std::unique_ptr<LineSource>(std::move(source));
  }
  return std::unique_ptr<LineSource>(new PlainLineSource(file, path));
}

bool LineSource::fill() {
  // Keep the unfinished line at the front, then append fresh data after it.
  if (begin_ > 0) {
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (buffer_.size() - end_ < kChunkSize / 2) buffer_.resize(buffer_.size() + kChunkSize);
  const long got = readSome(buffer_.data() + end_, buffer_.size() - end_);
  if (got <= 0) {
    eof_ = true;
    return false;
  }
  end_ += std::size_t(got);
  return true;
}

bool LineSource::next(std::string_view& line, bool& terminated) {
  std::size_t scanned = begin_;  // bytes before this are known to hold no '\n'
  for (;;) {
    if (scanned < end_) {
      const void* nl = std::memchr(buffer_.data() + scanned, '\n', end_ - scanned);
      if (nl) {
        const auto pos = std::size_t(static_cast<const char*>(nl) - buffer_.data());
        line = std::string_view(buffer_.data() + begin_, pos - begin_);
        terminated = true;
        begin_ = pos + 1;
        return true;
      }
    }
    const std::size_t pending = end_ - begin_;
    if (eof_ || !fill()) {
      if (begin_ == end_) return false;
      line = std::string_view(buffer_.data() + begin_, end_ - begin_);
      terminated = false;
      begin_ = end_;
      return true;
    }
    scanned = begin_ + pending;  // fill() moved the pending bytes to the front
  }
}

}  // namespace cicerone::io
