#pragma once
// A vessel running live: the runtime on real pseudo-terminals and sockets fed by
// a WirePlayer, with the GPS/INS EKF fusing GPS, IMU and compass. The run's
// states and measurements are kept as JSON lines for the test to read back.

#include <nlohmann/json.hpp>

#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "live_survey.hpp"
#include "run/runtime.hpp"
#include "temp_dir.hpp"

namespace sf::test {

struct LiveVesselOptions {
  double duration_s = 20;
  /// serial (a pseudo-terminal), tcp (the vessel connects to a server) or udp.
  std::string gps_transport = "serial";
  /// Scenario switches (outages, jumps), before the survey is written.
  std::function<void(sim::SurveyConfig&)> scenario;
  /// Extra YAML under `outputs:` (indented two spaces).
  std::string outputs;
  /// A YSI sonde on a pseudo-terminal (sensor "sonde"), for outputs.survey.
  bool sonde = false;
  /// Run the vessel as its own process (`seafuse run`, its log in run.log)
  /// with these extra environment variables ("NAME=value"), instead of in this
  /// one: for what must change the runtime's process only (libfaketime).
  std::vector<std::string> child_environment;
  bool in_child_process = false;
  /// The states and measurements as JSON lines (states(), measurements()):
  /// about 300 MB an hour, too much for a soak.
  bool json_files = true;
  /// outputs.truth on the simulator's truth.csv (accuracy in the summary).
  bool truth = true;
  /// Extra YAML under `queue:` (e.g. "capacity: 512").
  std::string queue = "reorder_window_ms: 100";
};

inline LiveVesselOptions live_options(double duration_s, std::string gps_transport = "serial") {
  LiveVesselOptions o;
  o.duration_s = duration_s;
  o.gps_transport = std::move(gps_transport);
  return o;
}

class LiveVessel {
 public:
  explicit LiveVessel(LiveVesselOptions options);

  /// Plays the whole survey (with `edit` injecting faults; it also runs at each
  /// event's time, so it can act on the wires), stops the runtime 0.5 s after
  /// the last byte, and returns its summary (empty for a child process: read
  /// its files and child_log()).
  RunSummary run(WirePlayer::Edit edit = {});
  /// A child process's log and exit status (after run()).
  std::string child_log() const;
  int child_status = -1;
  std::atomic<int> child_pid{0};  ///< while run() runs a child process

  /// Host time (= the survey's UTC time) at `s` seconds into the survey.
  TimeNs at(double s) const { return start_ns + static_cast<TimeNs>(s * 1e9); }
  double since_start(TimeNs t) const { return static_cast<double>(t - start_ns) * 1e-9; }

  template <class W = Wire>
  W& wire(const std::string& stream) {
    return dynamic_cast<W&>(*wires.at(stream));
  }
  const WirePlayer& player() const { return *player_; }

  /// The run's outputs, read back (after run()).
  std::vector<nlohmann::json> states() const;  ///< the EKF's
  std::vector<nlohmann::json> measurements(const std::string& sensor) const;
  const RunSummary::Sensor& sensor(const RunSummary& s, const std::string& name) const;
  const RunSummary::Filter& filter(const RunSummary& s) const { return s.filters.at(0); }

  TempDir dir;
  TimeNs start_ns = 0;
  sim::SurveyFiles files;
  std::map<std::string, std::unique_ptr<Wire>> wires;
  int udp_port = 0;

 private:
  LiveVesselOptions options_;
  void run_child(WirePlayer::Edit edit);
  std::filesystem::path vessel_file_;
  std::unique_ptr<Runtime> runtime_;
  std::unique_ptr<WirePlayer> player_;
};

/// From an aiding-type's health in a run's summary; nullptr when absent.
const AidingHealth* aiding(const RunSummary::Filter& f, const std::string& type);

/// The largest gap between consecutive receive times (s) of measurements whose
/// receive time lies in [from, to].
double largest_receive_gap_s(const std::vector<nlohmann::json>& measurements, TimeNs from, TimeNs to);

}  // namespace sf::test
