#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>

namespace cicerone::pipeline {

/// What a full queue does with a new item: wait for room (nothing is lost: logs, mapping) or
/// drop the oldest item (latency matters more than completeness: tracking, views).
enum class OverflowPolicy { Block, DropOldest };

/// A multi-producer, multi-consumer FIFO with a fixed capacity; counts what it drops.
template <typename T>
class BoundedQueue {
 public:
  BoundedQueue(std::size_t capacity, OverflowPolicy policy) : capacity_(capacity), policy_(policy) {}

  /// Returns false if the queue is closed.
  bool push(T item) {
    std::unique_lock lock(mutex_);
    if (policy_ == OverflowPolicy::Block) {
      not_full_.wait(lock, [&] { return closed_ || items_.size() < capacity_; });
    } else if (items_.size() >= capacity_) {
      items_.pop_front();
      ++dropped_;
    }
    if (closed_) return false;
    items_.push_back(std::move(item));
    ++pushed_;
    lock.unlock();
    not_empty_.notify_one();
    return true;
  }

  /// Waits up to `timeout` for an item; nullopt on timeout or when closed and drained.
  std::optional<T> pop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!not_empty_.wait_for(lock, timeout, [&] { return closed_ || !items_.empty(); }))
      return std::nullopt;
    if (items_.empty()) return std::nullopt;
    T item = std::move(items_.front());
    items_.pop_front();
    ++in_flight_;
    lock.unlock();
    not_full_.notify_one();
    return item;
  }

  /// The consumer calls this after it has finished with a popped item (see waitUntilDrained).
  void done() {
    std::lock_guard lock(mutex_);
    if (in_flight_ > 0) --in_flight_;
    if (items_.empty() && in_flight_ == 0) drained_.notify_all();
  }

  /// Blocks until every pushed item has been popped and marked done().
  void waitUntilDrained() {
    std::unique_lock lock(mutex_);
    drained_.wait(lock, [&] { return closed_ || (items_.empty() && in_flight_ == 0); });
  }

  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    not_empty_.notify_all();
    not_full_.notify_all();
    drained_.notify_all();
  }

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  std::size_t capacity() const { return capacity_; }
  unsigned long long dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }
  unsigned long long pushed() const {
    std::lock_guard lock(mutex_);
    return pushed_;
  }

 private:
  const std::size_t capacity_;
  const OverflowPolicy policy_;
  mutable std::mutex mutex_;
  std::condition_variable not_empty_, not_full_, drained_;
  std::deque<T> items_;
  bool closed_ = false;
  std::size_t in_flight_ = 0;
  unsigned long long dropped_ = 0;
  unsigned long long pushed_ = 0;
};

}  // namespace cicerone::pipeline
