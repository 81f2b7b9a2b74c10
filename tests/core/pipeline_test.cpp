// The pipeline every front end drives: the queue's order, routing by the
// filters' inputs, and what each consumer sees when.

#include "fusion/pipeline.hpp"

#include <gtest/gtest.h>

#include <thread>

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

}  // namespace
}  // namespace sf
