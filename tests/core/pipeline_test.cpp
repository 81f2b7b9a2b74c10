// The pipeline every front end drives: the queue's order, routing by the
// filters' inputs, and what each consumer sees when.

#include "fusion/pipeline.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "output/async_output.hpp"
#include "output/decimator.hpp"
#include "output/output_set.hpp"

namespace sf {
namespace {

// A filter that remembers what it fused and publishes one state per measurement,
// dated at it; its prediction is dated where asked, carrying what it has fused.
class RecordingFilter : public FilterPlugin {
 public:
  explicit RecordingFilter(std::vector<TimeNs>& fused) : fused_(fused) {}
  void process(const Measurement& m, FilterContext& context) override {
    fused_.push_back(m.header.t_valid_ns);
    FusedState s;
    s.t_ns = m.header.t_valid_ns;
    context.publish(s);
  }
  std::optional<FusedState> predict(TimeNs t) const override {
    FusedState s;
    s.t_ns = t;
    return s;
  }

 private:
  std::vector<TimeNs>& fused_;
};

// Records the order of the calls it gets, and what the filter had fused at each.
class Log : public FusionConsumer {
 public:
  explicit Log(const std::vector<TimeNs>& fused) : fused_(fused) {}
  void before_fusing(const Measurement& m) override { add("before", m.header.t_valid_ns); }
  void on_measurement(const Measurement& m) override { add("after", m.header.t_valid_ns); }
  void on_state(const FusedState& s) override { add("state", s.t_ns); }
  void on_end_of_data() override { add("end", -1); }
  void on_finished() override { add("finished", -1); }

  struct Call {
    std::string what;
    TimeNs t;
    std::size_t fused_so_far;
    bool operator==(const Call&) const = default;
  };
  std::vector<Call> calls;

 private:
  void add(std::string what, TimeNs t) { calls.push_back({std::move(what), t, fused_.size()}); }
  const std::vector<TimeNs>& fused_;
};

Measurement fix(std::string_view sensor, TimeNs t) {
  Measurement m;
  m.header.sensor = sensor;
  m.header.t_valid_ns = t;
  m.data = GnssFix{};
  return m;
}

std::unique_ptr<FilterChannel> recording_channel(Pipeline& pipeline, std::vector<TimeNs>& fused) {
  return std::make_unique<FilterChannel>("rec", nullptr, std::make_unique<RecordingFilter>(fused),
                                         pipeline.state_handler());
}

TEST(Pipeline, MeasurementsReachTheirFiltersInTimeOrderAndConsumersAroundThem) {
  // Given a filter reading "gps" (listed twice) but not "other", and two sources
  // pushing out of step,
  Pipeline pipeline(MeasurementQueue::Options{});
  std::vector<TimeNs> fused;
  pipeline.add_filter(recording_channel(pipeline, fused), {"gps", "gps"});
  Log log(fused);
  pipeline.add_consumer(log);
  MeasurementQueue& q = pipeline.queue();
  const SourceId a = q.add_source("a", false), b = q.add_source("b", false);
  q.push(a, fix("gps", 30));
  q.push(b, fix("gps", 10));
  q.push(b, fix("other", 20));
  q.push(b, fix("gps", 40));
  q.finish_source(a);
  q.finish_source(b);
  // when it fuses,
  pipeline.fuse();
  // then the filter fused the gps fixes once each, in time order; each consumer
  // saw a measurement before (nothing of it fused yet) and after (fused), the
  // state it caused in between, and the ends last.
  EXPECT_EQ(fused, (std::vector<TimeNs>{10, 30, 40}));
  const std::vector<Log::Call> expected{{"before", 10, 0},  {"state", 10, 1},  {"after", 10, 1}, {"before", 20, 1},
                                        {"after", 20, 1},   {"before", 30, 1}, {"state", 30, 2}, {"after", 30, 2},
                                        {"before", 40, 2},  {"state", 40, 3},  {"after", 40, 3}, {"end", -1, 3},
                                        {"finished", -1, 3}};
  EXPECT_EQ(log.calls, expected);
  const Pipeline::Stats stats = pipeline.stats();
  EXPECT_EQ(stats.measurements_in, 4u);
  EXPECT_EQ(stats.states_out, 3u);
}

TEST(Pipeline, ASourceFedFromAnotherThreadIsFusedCompletelyUnderBackPressure) {
  // Given more measurements than the queue lets a replay hold ahead of fusion,
  // pushed from a feeder thread that waits for space,
  Pipeline pipeline(MeasurementQueue::Options{});
  std::vector<TimeNs> fused;
  pipeline.add_filter(recording_channel(pipeline, fused), {"gps"});
  MeasurementQueue& q = pipeline.queue();
  const SourceId source = q.add_source("feeder", false);
  constexpr int kCount = 3 * static_cast<int>(MeasurementQueue::kReplayAhead);
  std::thread feeder([&] {
    for (int i = 0; i < kCount; ++i) {
      if (!q.wait_for_space()) break;  // closed: cannot happen here, and fused.size() would say so
      q.push(source, fix("gps", i));
    }
    q.finish_source(source);
  });
  // when it fuses on this thread,
  pipeline.fuse();
  feeder.join();
  // then every one was fused, in order, and the queue never held more than allowed.
  ASSERT_EQ(fused.size(), static_cast<std::size_t>(kCount));
  for (int i = 0; i < kCount; ++i) ASSERT_EQ(fused[i], i);
  EXPECT_LE(q.stats().max_size, MeasurementQueue::kReplayAhead);
  EXPECT_EQ(q.stats().late, 0u);
}

TEST(Pipeline, AReplaySourceFarAheadOfAnotherDoesNotStallFusion) {
  // Given one replay thread that pushes more of source a than the queue lets a
  // replay hold ahead of fusion before source b has pushed anything (so nothing
  // of a may go yet: b's watermark holds it back),
  Pipeline pipeline(MeasurementQueue::Options{});
  std::vector<TimeNs> fused;
  pipeline.add_filter(recording_channel(pipeline, fused), {"gps"});
  MeasurementQueue& q = pipeline.queue();
  const SourceId a = q.add_source("a", false), b = q.add_source("b", false);
  constexpr int kAhead = 2 * static_cast<int>(MeasurementQueue::kReplayAhead);
  std::atomic<bool> done{false};
  std::thread feeder([&] {
    for (int i = 0; i < kAhead; ++i) {
      if (!q.wait_for_space()) return;
      q.push(a, fix("gps", 2 * i));
    }
    for (int i = 0; i < kAhead; ++i) {
      if (!q.wait_for_space()) return;
      q.push(b, fix("gps", 2 * i + 1));
    }
    q.finish_source(a);
    q.finish_source(b);
  });
  // A stall would hang: after 20 s the queue is closed, and the count says so.
  std::thread watchdog([&] {
    for (int i = 0; i < 200 && !done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!done) q.close();
  });
  // when it fuses,
  pipeline.fuse();
  done = true;
  feeder.join();
  watchdog.join();
  // then everything was fused, in time order.
  ASSERT_EQ(fused.size(), static_cast<std::size_t>(2 * kAhead));
  for (int i = 0; i < 2 * kAhead; ++i) ASSERT_EQ(fused[i], i);
}

// A filter that builds a state only when one is wanted, and counts what it built.
class AskingFilter : public FilterPlugin {
 public:
  explicit AskingFilter(std::vector<TimeNs>& built) : built_(built) {}
  void process(const Measurement& m, FilterContext& context) override {
    if (!context.wants_state(m.header.t_valid_ns)) return;
    built_.push_back(m.header.t_valid_ns);
    FusedState s;
    s.t_ns = m.header.t_valid_ns;
    context.publish(s);
  }
  std::optional<FusedState> predict(TimeNs) const override { return std::nullopt; }

 private:
  std::vector<TimeNs>& built_;
};

// Takes the states at multiples of `every_ns` (none when 0), and records all it gets.
class Picky : public FusionConsumer {
 public:
  explicit Picky(TimeNs every_ns) : every_ns_(every_ns) {}
  bool wants_state(std::string_view filter, TimeNs t) const override {
    return filter == "asker" && every_ns_ > 0 && t % every_ns_ == 0;
  }
  void on_state(const FusedState& s) override { got.push_back(s.t_ns); }
  std::vector<TimeNs> got;

 private:
  TimeNs every_ns_;
};

void fuse_fixes(Pipeline& pipeline, int count) {
  MeasurementQueue& q = pipeline.queue();
  const SourceId source = q.add_source("replay", false);
  for (int i = 1; i <= count; ++i) q.push(source, fix("gps", 10 * i));
  q.finish_source(source);
  pipeline.fuse();
}

TEST(Pipeline, AStateIsBuiltOnlyWhenSomeConsumerTakesIt) {
  // Given a filter that asks before building, and consumers that take every
  // second state, every third, or none,
  Pipeline pipeline(MeasurementQueue::Options{});
  std::vector<TimeNs> built;
  pipeline.add_filter(std::make_unique<FilterChannel>("asker", nullptr, std::make_unique<AskingFilter>(built),
                                                      pipeline.state_handler()),
                      {"gps"});
  Picky second(20), third(30), none(0);
  pipeline.add_consumer(second);
  pipeline.add_consumer(third);
  pipeline.add_consumer(none);
  // when six fixes are fused,
  fuse_fixes(pipeline, 6);
  // then only the states one of them takes were built, and each consumer got
  // those (a consumer may get more than it asked for).
  const std::vector<TimeNs> wanted{20, 30, 40, 60};
  EXPECT_EQ(built, wanted);
  EXPECT_EQ(second.got, wanted);
  EXPECT_EQ(none.got, wanted);
  EXPECT_EQ(pipeline.stats().states_out, 4u);
}

TEST(Pipeline, WithNoConsumerTakingStatesNoneIsBuilt) {
  Pipeline pipeline(MeasurementQueue::Options{});
  std::vector<TimeNs> built;
  pipeline.add_filter(std::make_unique<FilterChannel>("asker", nullptr, std::make_unique<AskingFilter>(built),
                                                      pipeline.state_handler()),
                      {"gps"});
  Picky none(0);
  pipeline.add_consumer(none);
  fuse_fixes(pipeline, 6);
  EXPECT_TRUE(built.empty());
}

// An output that decimates its states itself, as the DDS topics do, and records them.
class DecimatingOutput : public Output {
 public:
  DecimatingOutput(StateDemand demand, std::vector<TimeNs>& written)
      : demand_(std::move(demand)), decimator_(demand_.rate_hz), written_(written) {}
  StateDemand state_demand() const override { return demand_; }
  void on_state(const FusedState& s) override {
    if (!demand_.filter.empty() && s.filter != demand_.filter) return;
    if (decimator_.admit(s.filter, s.t_ns)) written_.push_back(s.t_ns);
  }
  std::string describe() const override { return "decimating"; }

 private:
  StateDemand demand_;
  Decimator decimator_;
  std::vector<TimeNs>& written_;
};

TEST(OutputSet, AskedForStatesAtItsOutputsRatesWritesWhatEachWouldHaveWrittenOfThemAll) {
  // Given a 10 Hz output of the EKF's states and a 4 Hz one of the KF's, and 100 Hz
  // states of both with some jitter,
  std::vector<TimeNs> ekf_10hz, kf_4hz;
  OutputSet outputs(/*replay=*/true);
  outputs.add(std::make_unique<DecimatingOutput>(StateDemand{true, "ekf", 10.0}, ekf_10hz));
  outputs.add(std::make_unique<DecimatingOutput>(StateDemand{true, "kf", 4.0}, kf_4hz));
  Decimator all_ekf(10.0), all_kf(4.0);
  std::vector<TimeNs> expected_ekf, expected_kf;
  std::size_t built = 0;
  for (int i = 0; i < 1000; ++i) {
    const TimeNs t = i * 10'000'000LL + (i % 7) * 300'000LL;
    for (const char* filter : {"ekf", "kf", "other"}) {
      // what each output would have written had it been handed every state
      if (std::string_view(filter) == "ekf" && all_ekf.admit(filter, t)) expected_ekf.push_back(t);
      if (std::string_view(filter) == "kf" && all_kf.admit(filter, t)) expected_kf.push_back(t);
      // when the states are built only where the set wants one,
      if (!outputs.wants_state(filter, t)) continue;
      ++built;
      FusedState s;
      s.t_ns = t;
      s.filter = filter;
      outputs.on_state(s);
    }
  }
  outputs.close();
  // then each output wrote the same states, and only those were built: at most
  // 10 + 4 a second over the 10 s, plus each decimator's first, of 3000.
  EXPECT_EQ(ekf_10hz, expected_ekf);
  EXPECT_EQ(kf_4hz, expected_kf);
  EXPECT_EQ(built, expected_ekf.size() + expected_kf.size());
  EXPECT_LE(built, 10u * (10 + 4) + 2);
}

TEST(OutputSet, AnOutputOfMeasurementsOnlyWantsNoState) {
  std::vector<TimeNs> written;
  OutputSet outputs(/*replay=*/true);
  outputs.add(std::make_unique<DecimatingOutput>(StateDemand{false, "", 0}, written));
  EXPECT_FALSE(outputs.wants_state("ekf", 0));
  outputs.close();
}

// An output whose thread can be held: on_state blocks while `held` is set.
class HeldOutput : public Output {
 public:
  StateDemand state_demand() const override { return {true, "", 0}; }
  void on_state(const FusedState& s) override {
    std::unique_lock lock(mutex);
    released.wait(lock, [this] { return !held; });
    written.push_back(s.t_ns);
  }
  std::string describe() const override { return "held"; }
  void release() {
    {
      std::lock_guard lock(mutex);
      held = false;
    }
    released.notify_all();
  }
  std::vector<TimeNs> snapshot() {
    std::lock_guard lock(mutex);
    return written;
  }

  std::mutex mutex;
  std::condition_variable released;
  bool held = true;
  std::vector<TimeNs> written;
};

FusedState state_at(TimeNs t) {
  FusedState s;
  s.t_ns = t;
  s.filter = "ekf";
  return s;
}

// Replaying, a full queue makes the producer wait, so an output far slower than
// fusion still gets every state, in order, however they were handed over.
TEST(AsyncOutput, InAReplayASlowOutputGetsEveryStateInOrder) {
  auto output = std::make_unique<HeldOutput>();
  HeldOutput& held = *output;
  AsyncOutput async(std::move(output), /*capacity=*/16, /*wait_when_full=*/true);
  std::thread releaser([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    held.release();
  });
  std::vector<TimeNs> expected;
  for (TimeNs t = 0; t < 3000; ++t) {
    async.on_state(state_at(t));
    expected.push_back(t);
    if (t % 37 == 0) async.hand_over();  // batches of odd sizes, some past the capacity
  }
  async.close();
  releaser.join();
  EXPECT_EQ(held.written, expected);
  EXPECT_EQ(async.dropped(), 0u);
  EXPECT_EQ(async.written(), 3000u);
}

// Live, fusion never waits: behind a stuck output the queue keeps the newest
// `capacity` entries, and every entry is either written or counted as dropped.
TEST(AsyncOutput, LiveAStuckOutputLosesTheOldestAndCountsThem) {
  auto output = std::make_unique<HeldOutput>();
  HeldOutput& held = *output;
  AsyncOutput async(std::move(output), /*capacity=*/16, /*wait_when_full=*/false);
  async.on_state(state_at(0));
  async.hand_over();
  // the output's thread is now stuck on state 0 (or about to be)
  constexpr TimeNs kTotal = 1000;
  for (TimeNs t = 1; t < kTotal; ++t) {
    async.on_state(state_at(t));
    if (t % 10 == 0) async.hand_over();
  }
  async.hand_over();
  held.release();
  async.close();
  const std::vector<TimeNs>& written = held.written;
  EXPECT_EQ(written.size() + async.dropped(), static_cast<std::size_t>(kTotal));
  EXPECT_GT(async.dropped(), 0u);
  ASSERT_GE(written.size(), 16u);
  EXPECT_TRUE(std::is_sorted(written.begin(), written.end()));
  for (std::size_t i = 0; i < 16; ++i) EXPECT_EQ(written[written.size() - 16 + i], kTotal - 16 + i);
}

// What fusion hands the set during a batch reaches the output's thread at the
// batch's end, not when enough has gathered (or the run ends).
TEST(OutputSet, AStateReachesItsOutputAtTheEndOfFusionsBatch) {
  auto output = std::make_unique<HeldOutput>();
  HeldOutput& held = *output;
  held.release();
  OutputSet outputs(/*replay=*/false);
  outputs.add(std::move(output));
  outputs.on_state(state_at(42));
  outputs.on_batch_end();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (held.snapshot().empty() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(held.snapshot(), std::vector<TimeNs>{42});
  outputs.close();
}

}  // namespace
}  // namespace sf
