#include "drivers/session_playback_source.h"

#include <filesystem>
#include <mutex>

namespace cicerone::drivers {

class SessionPlaybackSource::Producer : public MessageProducer {
 public:
  explicit Producer(std::unique_ptr<io::SessionStore> store) : store_(std::move(store)) {}

  bool produce(std::vector<sensors::Message>& out) override {
    while (next_ >= chunk_.size()) {
      if (finished_) return false;
      auto chunk = store_->readJournal(last_seq_, kChunk);
      if (!chunk.ok()) {
        addIssue(chunk.error().message);  // a damaged page: what came before is played
        finished_ = true;
        return false;
      }
      chunk_ = std::move(*chunk);
      next_ = 0;
      if (chunk_.size() < kChunk) finished_ = true;
      if (chunk_.empty()) return false;
      last_seq_ = chunk_.back().seq;
    }
    const io::JournalRecord& r = chunk_[next_++];
    auto message = io::decodeMessage(r.kind, r.payload.data(), r.payload.size(), store_->where(r.seq));
    if (!message.ok()) {
      addIssue(message.error().message);
      return true;  // skipped; the next call goes on
    }
    out.push_back(std::move(*message));
    return true;
  }

  unsigned long long errorCount() const override {
    std::lock_guard lock(mutex_);
    return issues_.size();
  }
  std::vector<std::string> issues() const {
    std::lock_guard lock(mutex_);
    return issues_;
  }

 private:
  static constexpr std::size_t kChunk = 256;
  void addIssue(std::string what) {
    std::lock_guard lock(mutex_);
    issues_.push_back(std::move(what));
  }
  std::unique_ptr<io::SessionStore> store_;
  std::vector<io::JournalRecord> chunk_;
  std::size_t next_ = 0;
  std::int64_t last_seq_ = 0;
  bool finished_ = false;
  mutable std::mutex mutex_;
  std::vector<std::string> issues_;
};

SessionPlaybackSource::SessionPlaybackSource(std::string name, std::unique_ptr<Producer> producer, Producer* raw)
    : PacedSource(std::move(name), std::move(producer)), producer_(raw) {}

Result<std::unique_ptr<SessionPlaybackSource>> SessionPlaybackSource::open(const std::string& path) {
  auto store = io::SessionStore::open(path, io::SessionStore::Mode::ReadOnly);
  if (!store.ok()) return store.error();
  auto summary = (*store)->journalSummary();
  if (!summary.ok()) return summary.error();
  auto producer = std::make_unique<Producer>(std::move(*store));
  Producer* raw = producer.get();
  std::unique_ptr<SessionPlaybackSource> source(new SessionPlaybackSource(
      "session " + std::filesystem::path(path).filename().string(), std::move(producer), raw));
  source->summary_ = *summary;
  return source;
}

std::vector<std::string> SessionPlaybackSource::issues() const { return producer_->issues(); }

}  // namespace cicerone::drivers
