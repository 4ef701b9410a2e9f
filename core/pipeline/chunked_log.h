#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace cicerone::pipeline {

/// An append-only sequence whose snapshots are cheap: full chunks are immutable and shared
/// between the writer and every snapshot, only the partial last chunk is copied. A view that
/// was taken earlier is never changed by later appends.
template <typename T, std::size_t kChunkSize = 4096>
class ChunkedLog {
 public:
  using Chunk = std::vector<T>;

  /// An immutable view of the log at one moment.
  struct View {
    std::vector<std::shared_ptr<const Chunk>> chunks;
    /// The last chunk is a copy of the one still being filled (it will not be seen again).
    bool last_is_partial = false;
    std::size_t size() const {
      std::size_t n = 0;
      for (const auto& c : chunks) n += c->size();
      return n;
    }
    bool empty() const { return chunks.empty(); }
    template <typename F>
    void forEach(F&& f) const {
      for (const auto& c : chunks)
        for (const auto& v : *c) f(v);
    }
    const T* last() const { return chunks.empty() ? nullptr : &chunks.back()->back(); }
  };

  void append(const T& value) {
    if (!current_) {
      current_ = std::make_shared<Chunk>();
      current_->reserve(kChunkSize);
    }
    current_->push_back(value);
    ++size_;
    if (current_->size() == kChunkSize) {
      full_.push_back(std::move(current_));
      current_.reset();
    }
  }

  View view() const {
    View v;
    v.chunks.reserve(full_.size() + 1);
    for (const auto& c : full_) v.chunks.push_back(c);
    if (current_ && !current_->empty()) {
      v.chunks.push_back(std::make_shared<const Chunk>(*current_));
      v.last_is_partial = true;
    }
    return v;
  }

  std::size_t size() const { return size_; }
  const T* last() const {
    if (current_ && !current_->empty()) return &current_->back();
    return full_.empty() ? nullptr : &full_.back()->back();
  }
  void clear() {
    full_.clear();
    current_.reset();
    size_ = 0;
  }

 private:
  std::vector<std::shared_ptr<const Chunk>> full_;
  std::shared_ptr<Chunk> current_;
  std::size_t size_ = 0;
};

}  // namespace cicerone::pipeline
