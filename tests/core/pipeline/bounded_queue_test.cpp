#include <gtest/gtest.h>

#include <thread>

#include "core/pipeline/bounded_queue.h"
#include "core/pipeline/chunked_log.h"
#include "core/pipeline/rate_meter.h"

using namespace cicerone::pipeline;
using namespace std::chrono_literals;

TEST(BoundedQueue, DropOldestKeepsNewestAndCounts) {
  BoundedQueue<int> q(3, OverflowPolicy::DropOldest);
  for (int i = 0; i < 10; ++i) q.push(i);
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped(), 7u);
  EXPECT_EQ(q.pushed(), 10u);
  EXPECT_EQ(*q.pop(1ms), 7);
  EXPECT_EQ(*q.pop(1ms), 8);
  EXPECT_EQ(*q.pop(1ms), 9);
  EXPECT_FALSE(q.pop(1ms));
}

TEST(BoundedQueue, BlockLosesNothingUnderAFastProducer) {
  BoundedQueue<int> q(4, OverflowPolicy::Block);
  std::thread producer([&] {
    for (int i = 0; i < 10000; ++i) q.push(i);
  });
  long long sum = 0;
  int expected = 0;
  bool in_order = true;
  for (int n = 0; n < 10000; ++n) {
    auto v = q.pop(1000ms);
    ASSERT_TRUE(v);
    in_order &= (*v == expected++);
    sum += *v;
    q.done();
  }
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(sum, 10000LL * 9999 / 2);
  EXPECT_EQ(q.dropped(), 0u);
  q.waitUntilDrained();
}

TEST(BoundedQueue, CloseWakesABlockedProducerAndConsumer) {
  BoundedQueue<int> q(1, OverflowPolicy::Block);
  q.push(1);
  std::thread producer([&] { EXPECT_FALSE(q.push(2)); });
  std::this_thread::sleep_for(20ms);
  q.close();
  producer.join();
  BoundedQueue<int> empty(1, OverflowPolicy::Block);
  std::thread consumer([&] { EXPECT_FALSE(empty.pop(5000ms)); });
  std::this_thread::sleep_for(20ms);
  empty.close();
  consumer.join();
}

TEST(ChunkedLog, ViewsAreImmutableSnapshots) {
  ChunkedLog<int, 4> log;
  for (int i = 0; i < 6; ++i) log.append(i);
  const auto v1 = log.view();
  for (int i = 6; i < 20; ++i) log.append(i);
  const auto v2 = log.view();
  EXPECT_EQ(v1.size(), 6u);
  EXPECT_EQ(v2.size(), 20u);
  std::vector<int> seen;
  v1.forEach([&](int x) { seen.push_back(x); });
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(*v2.last(), 19);
  // Full chunks are shared, not copied.
  EXPECT_EQ(v1.chunks[0].get(), v2.chunks[0].get());
}

TEST(RateMeter, MeasuresSourceRate) {
  RateMeter m(2.0);
  for (int i = 0; i < 100; ++i) m.tick(1000.0 + i * 0.0133333);  // 75 Hz
  EXPECT_NEAR(m.rateHz(), 75.0, 0.5);
  EXPECT_EQ(m.count(), 100u);
}
