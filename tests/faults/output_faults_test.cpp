// Outputs that cannot write: the survey database's disk fills up under a live
// vessel, and space comes back.

#include <gtest/gtest.h>

#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "Diagnostics.h"
#include "DiagnosticsPubSubTypes.h"
#include "dds/participant.hpp"
#include "dds/topic.hpp"

#include "live_vessel.hpp"

namespace sf::test {
namespace {

/// A small tmpfs of this process's own (a private mount namespace: nobody else
/// sees it), which the test can fill and empty again. Needs root (CAP_SYS_ADMIN),
/// as scripts/test runs; called before the test starts any thread, so every
/// thread of the run shares the namespace.
class SmallDisk {
 public:
  SmallDisk(const std::filesystem::path& where, std::size_t bytes) : path_(where) {
    std::filesystem::create_directories(where);
    if (unshare(CLONE_NEWNS) != 0) throw std::runtime_error(std::string("unshare: ") + std::strerror(errno));
    // Private first, so that the mount below does not propagate to the host's namespace.
    if (mount("none", "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
      throw std::runtime_error(std::string("mount --make-rprivate /: ") + std::strerror(errno));
    const std::string size = "size=" + std::to_string(bytes);
    if (mount("tmpfs", where.c_str(), "tmpfs", 0, size.c_str()) != 0)
      throw std::runtime_error("mount tmpfs " + where.string() + ": " + std::strerror(errno));
  }
  ~SmallDisk() { umount2(path_.c_str(), MNT_DETACH); }

  /// Writes a ballast file until the disk refuses more; returns its size.
  std::uintmax_t fill() {
    std::ofstream out(path_ / "ballast", std::ios::binary);
    const std::vector<char> block(4096, 'x');
    std::uintmax_t written = 0;
    while (out.write(block.data(), static_cast<std::streamsize>(block.size())) && out.flush()) written += block.size();
    return written;
  }
  void free_space() { std::filesystem::remove(path_ / "ballast"); }

 private:
  std::filesystem::path path_;
};

/// (sensor, seq) of every record in the GeoPackage's samples layer.
std::vector<std::pair<std::string, std::int64_t>> samples_in(const std::filesystem::path& geopackage) {
  GDALAllRegister();
  auto* dataset = static_cast<GDALDataset*>(GDALOpenEx(geopackage.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr));
  if (!dataset) throw std::runtime_error("cannot open " + geopackage.string());
  std::vector<std::pair<std::string, std::int64_t>> out;
  OGRLayer* layer = dataset->GetLayerByName("samples");
  for (auto& feature : *layer)
    out.emplace_back(feature->GetFieldAsString("sensor"), feature->GetFieldAsInteger64("seq"));
  GDALClose(dataset);
  return out;
}

struct OutputReport {
  TimeNs host_ns;
  std::string state, last_error;
  std::uint64_t held;
};

TEST(OutputFaults, TheSurveyDiskFillsUpAndEverySondeSampleIsWrittenOnceSpaceReturns) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root (scripts/test runs as root)";
  // Given a live vessel with a sonde whose survey database sits on a 4 MiB disk,
  TempDir disk_dir;
  SmallDisk disk(disk_dir / "disk", 4 << 20);
  const auto geopackage = disk_dir / "disk" / "survey.gpkg";
  const int domain = test_domain(8);
  auto options = live_options(18);
  options.sonde = true;
  options.outputs = "  survey: {filter: ekf, geopackage: " + geopackage.string() +
                    "}\n"
                    "  dds:\n    - {domain: " +
                    std::to_string(domain) +
                    ", interfaces: [127.0.0.1], peers: [127.0.0.1], topics: [{type: diagnostics, period_s: 0.5}]}\n";
  LiveVessel v(options);
  auto participant = make_participant(DdsParticipantOptions::loopback(domain));
  std::mutex mutex;
  std::vector<OutputReport> reports;  // the survey output's, in arrival order
  TopicReader<msg::OutputDiagnostics, msg::OutputDiagnosticsPubSubType> diagnostics(
      *participant, "seafuse/fault_boat/diagnostics/outputs",
      TopicQos{.reliable = true, .history_depth = 1, .transient_local = true}, [&](const msg::OutputDiagnostics& m) {
        if (m.output().rfind("survey ", 0) != 0) return;
        std::lock_guard lock(mutex);
        reports.push_back({host_now_ns(), m.state(), m.last_error(), m.held()});
      });
  std::ostringstream log;
  auto log_sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(log);
  spdlog::default_logger()->sinks().push_back(log_sink);
  // when the disk is full from 5 s to 11 s into the survey,
  const TimeNs full_from = v.at(5), full_to = v.at(11);
  bool filled = false, freed = false;
  std::uintmax_t ballast = 0;
  const RunSummary s = v.run([&](WireEvent& e) {
    if (!filled && e.t_ns >= full_from) ballast = disk.fill(), filled = true;
    if (!freed && e.t_ns >= full_to) disk.free_space(), freed = true;
    return true;
  });
  auto& sinks = spdlog::default_logger()->sinks();
  sinks.erase(std::remove(sinks.begin(), sinks.end(), log_sink), sinks.end());
  ASSERT_TRUE(filled && freed);
  EXPECT_GT(ballast, 0u) << "the disk had space before";

  // then every sample the sonde sent is in the database once,
  const std::uint64_t sent = v.sensor(s, "sonde").counters.messages;
  EXPECT_GE(sent, 16u) << "about one a second for 18 s";
  const auto samples = samples_in(geopackage);
  EXPECT_EQ(samples.size(), sent);
  const std::set<std::pair<std::string, std::int64_t>> distinct(samples.begin(), samples.end());
  EXPECT_EQ(distinct.size(), samples.size()) << "a sample written twice";
  // the log named the file and said the records are held,
  const std::string text = log.str();
  const auto error = text.find(geopackage.string());
  ASSERT_NE(error, std::string::npos) << text;
  EXPECT_NE(text.find("holding the records in memory", error), std::string::npos) << text;
  EXPECT_NE(text.find("writing again", error), std::string::npos) << text;
  // the diagnostics said "failing", holding samples, with the error, while the
  // disk was full (after the first flush into it, within 1 s), and "ok" at the end,
  {
    std::lock_guard lock(mutex);
    int failing = 0;
    std::uint64_t most_held = 0;
    for (const auto& r : reports) {
      if (r.state != "failing") continue;
      ++failing;
      most_held = std::max(most_held, r.held);
      EXPECT_NE(r.last_error.find(geopackage.string()), std::string::npos) << r.last_error;
      EXPECT_GT(r.host_ns, full_from);
    }
    EXPECT_GE(failing, 8) << "6 s full, reported every 0.5 s";
    EXPECT_GE(most_held, 4u) << "a sample a second for at least the 5 s from the first failure";
    ASSERT_FALSE(reports.empty());
    EXPECT_EQ(reports.back().state, "ok");
    EXPECT_EQ(reports.back().held, 0u);
  }
  // and the filter and the other outputs went on meanwhile: the states file
  // has the IMU's 100 Hz through the full disk.
  int states_while_full = 0;
  for (const auto& st : v.states()) {
    const TimeNs t = st["t_ns"].get<TimeNs>();
    states_while_full += t > full_from && t < full_to;
  }
  EXPECT_GT(states_while_full, 0.9 * 6 * 100);
}

}  // namespace
}  // namespace sf::test
