// The queue's ordering rules: watermarks, the reorder window, lateness, bounds.

#include <gtest/gtest.h>

#include <thread>

#include "queue/measurement_queue.hpp"

namespace sf {
namespace {

using namespace std::chrono_literals;

Measurement at(TimeNs t) {
  Measurement m;
  m.header.t_valid_ns = t;
  return m;
}

MeasurementQueue make(std::chrono::nanoseconds window = 100ms, std::size_t capacity = 1000) {
  return MeasurementQueue(MeasurementQueue::Options{window, capacity});
}

TEST(MeasurementQueue, MergesTwoReplaysInTimeOrderWhateverTheArrivalOrder) {
  auto q = make();
  const SourceId fast = q.add_source("imu", false);
  const SourceId slow = q.add_source("gps", false);
  // Given the IMU's data arrives well ahead of the GPS's,
  for (TimeNs t = 0; t < 100; t += 10) q.push(fast, at(t));
  q.push(slow, at(5));
  q.push(slow, at(55));
  q.finish_source(fast);
  q.finish_source(slow);
  // then everything comes out in time order.
  std::vector<TimeNs> order;
  while (auto item = q.pop()) order.push_back(item->measurement.header.t_valid_ns);
  EXPECT_EQ(order, (std::vector<TimeNs>{0, 5, 10, 20, 30, 40, 50, 55, 60, 70, 80, 90}));
  EXPECT_EQ(q.stats().late, 0u);
}

TEST(MeasurementQueue, HoldsDataUntilEverySourceHasReportedPastIt) {
  auto q = make();
  const SourceId a = q.add_source("a", false), b = q.add_source("b", false);
  q.push(a, at(100));
  std::atomic<bool> released{false};
  std::thread consumer([&] {
    auto item = q.pop();
    released = true;
    EXPECT_EQ(item->measurement.header.t_valid_ns, 50);
  });
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(released);  // b has said nothing yet: a's 100 must wait
  q.push(b, at(50));       // b's 50 is earliest and b's watermark passes it
  consumer.join();
  EXPECT_TRUE(released);
}

TEST(MeasurementQueue, LiveDataIsReleasedAfterTheReorderWindowWhenASourceIsSilent) {
  auto q = make(30ms);
  const SourceId imu = q.add_source("imu", true);
  q.add_source("silent_gps", true);
  q.push(imu, at(1000));
  const auto start = std::chrono::steady_clock::now();
  auto item = q.pop();
  const auto waited = std::chrono::steady_clock::now() - start;
  ASSERT_TRUE(item);
  EXPECT_GE(waited, 25ms);  // held for about the window, not forever
}

TEST(MeasurementQueue, DataOlderThanWhatWasReleasedIsDroppedAsLate) {
  auto q = make(10ms);
  const SourceId imu = q.add_source("imu", true);
  const SourceId gps = q.add_source("gps", true);
  q.push(imu, at(1000));
  ASSERT_EQ(q.pop()->measurement.header.t_valid_ns, 1000);  // released by the window
  EXPECT_EQ(q.push(gps, at(900)), MeasurementQueue::PushResult::late);
  EXPECT_EQ(q.push(gps, at(1000)), MeasurementQueue::PushResult::accepted);  // equal is in order
  EXPECT_EQ(q.stats().late, 1u);
}

TEST(MeasurementQueue, IsBoundedAndCountsOverflow) {
  auto q = make(1h, 16);
  const SourceId live = q.add_source("live", true);
  q.add_source("silent", true);
  for (int i = 0; i < 20; ++i) q.push(live, at(i));
  EXPECT_EQ(q.size(), 16u);
  EXPECT_EQ(q.stats().overflow, 4u);
  // Full: the oldest is released at once, ahead of the ordering rule, and counted.
  EXPECT_EQ(q.pop()->measurement.header.t_valid_ns, 0);
  EXPECT_EQ(q.stats().forced, 1u);
}

TEST(MeasurementQueue, EqualTimesLeaveInArrivalOrder) {
  auto q = make();
  const SourceId a = q.add_source("a", false), b = q.add_source("b", false);
  Measurement first = at(7), second = at(7), third = at(7);
  first.header.seq = 1;
  second.header.seq = 2;
  third.header.seq = 3;
  q.push(b, first);
  q.push(a, second);
  q.push(b, third);
  q.finish_source(a);
  q.finish_source(b);
  EXPECT_EQ(q.pop()->measurement.header.seq, 1u);
  EXPECT_EQ(q.pop()->measurement.header.seq, 2u);
  EXPECT_EQ(q.pop()->measurement.header.seq, 3u);
  EXPECT_FALSE(q.pop());
}

// A batch is pushed as its measurements one by one would be: merged by time with
// another source, ties in the batch's order, late and overflowing ones counted,
// and the watermark moved to the batch's latest.
TEST(MeasurementQueue, ABatchIsPushedAsItsMeasurementsOneByOne) {
  auto q = make(10ms, 6);
  const SourceId imu = q.add_source("imu", true);
  const SourceId gps = q.add_source("gps", true);
  q.push(gps, at(15));
  ASSERT_EQ(q.pop()->measurement.header.t_valid_ns, 15);  // released by the window
  std::vector<Measurement> batch{at(10), at(20), at(20), at(40), at(30), at(50), at(60), at(70), at(80)};
  for (std::size_t i = 0; i < batch.size(); ++i) batch[i].header.seq = i;
  const auto result = q.push_batch(imu, batch);
  EXPECT_EQ(result.late, 1u);      // 10, before the 15 already released
  EXPECT_EQ(result.accepted, 6u);  // 20, 20, 40, 30, 50, 60: the queue holds 6
  EXPECT_EQ(result.overflow, 2u);  // 70 and 80
  EXPECT_EQ(q.stats().late, 1u);
  EXPECT_EQ(q.stats().overflow, 2u);
  EXPECT_EQ(q.watermark(imu), 80);
  q.push(gps, at(100));
  q.close();
  std::vector<std::uint64_t> seqs;
  std::vector<TimeNs> times;
  while (auto item = q.pop()) {
    times.push_back(item->measurement.header.t_valid_ns);
    if (item->measurement.header.t_valid_ns == 20) seqs.push_back(item->measurement.header.seq);
  }
  EXPECT_EQ(times, (std::vector<TimeNs>{20, 20, 30, 40, 50, 60}));
  EXPECT_EQ(seqs, (std::vector<std::uint64_t>{1, 2}));
}

TEST(MeasurementQueue, CloseReleasesWhatIsHeldInOrderThenEnds) {
  auto q = make();
  const SourceId a = q.add_source("a", false);
  q.add_source("never", false);
  q.push(a, at(3));
  q.push(a, at(1));
  q.close();
  EXPECT_EQ(q.pop()->measurement.header.t_valid_ns, 1);
  EXPECT_EQ(q.pop()->measurement.header.t_valid_ns, 3);
  EXPECT_FALSE(q.pop());
}

}  // namespace
}  // namespace sf
