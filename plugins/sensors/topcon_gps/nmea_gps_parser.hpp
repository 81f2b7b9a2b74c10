#pragma once
// NMEA 0183 GPS sentences → GNSS fixes, velocities and dual-antenna headings
// (docs/nmea-gps.md). Pure: bytes and receive times in, measurements and error
// reports out through a MeasurementSink; no I/O, no clock.
//
// Fixes are assembled per epoch: every sentence of one time of day, from any
// talker (GP, GL, GA, GB/BD, GN, GQ), goes into one fix (fix_epoch.hpp says
// which sentence gives which field), emitted once when the epoch closes:
//   - as soon as it holds what the stream's epochs hold: a position from the
//     best sentence the stream sends (its combined "GN" one, if it has one;
//     before anything is known, a GNS or GGA) and, if the stream sends GST
//     (learnt from one that came after its epoch had left) and the last epoch
//     had one, a GST — so a fix leaves with the sentence that completes it, not
//     a fix period later;
//   - else at the first timed sentence of the next epoch (one fix period late:
//     a receiver that sends GST at 1 Hz and GGA at 5 Hz), or at the end of
//     the stream.
// A sentence of an epoch already gone (a repeated burst) adds nothing: one fix
// and one velocity per epoch.
// Sentences, not the times bytes arrive at, decide: a stream gives the same
// fixes however it is cut into chunks.
// RMC or VTG give the velocity: whichever of the two arrives first is used from
// then on, so one velocity is never fused twice. Valid RMC and ZDA give the
// date. HDT or THS give the heading of a dual-antenna receiver's baseline. A
// sentence whose fields are empty (a receiver without a fix) is no data, not
// an error.

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fix_epoch.hpp"
#include "sf/geoid.hpp"
#include "sf/measurement_sink.hpp"
#include "sf/nmea.hpp"

namespace sf {

struct NmeaGpsConfig {
  /// User-equivalent range error (1σ, m) per fix type, indexed by FixType. The
  /// horizontal error (DRMS) is HDOP × UERE, so each horizontal axis gets
  /// σ = HDOP × UERE / √2 and the vertical σ = VDOP × UERE.
  std::array<double, 9> uere_m{0.0, 3.5, 0.7, 3.5, 0.03, 0.35, 15.0, 1.0, 1.0};
  /// VDOP assumed as this multiple of HDOP (GGA carries no VDOP).
  double vdop_over_hdop = 1.5;
  /// HDOP assumed when a fix arrives without one.
  double default_hdop = 2.0;
  /// 1σ of each horizontal velocity component from RMC speed and course.
  double sigma_velocity_mps = 0.1;
  /// The geoid separation when the receiver gives none; absent: the geoid
  /// model's (set_geoid), else 0.
  std::optional<double> geoid_separation_m;
  bool require_checksum = true;
  /// Fixes waiting for a date (from RMC or ZDA) before the host clock dates them.
  std::size_t max_undated_fixes = 20;
  /// Where velocity comes from: "auto" (the first of RMC or VTG seen), "RMC", "VTG",
  /// or "none".
  std::string velocity_from = "auto";
  /// How late the velocity is on the positions (a receiver's Doppler smoothing;
  /// `seafuse calibrate timing` measures it): each velocity is dated this much
  /// before the epoch it came with. Keep it below the fix interval.
  TimeNs velocity_latency_ns = 0;
  /// 1σ of a dual-antenna heading (HDT/THS): about 0.2° / baseline in metres.
  double sigma_heading_deg = 0.2;
  /// Fixes of quality 8 / mode S ("simulation") are a hazard on a real boat:
  /// ignored unless this is true.
  bool accept_simulation = false;
};

class NmeaGpsParser {
 public:
  explicit NmeaGpsParser(NmeaGpsConfig config) : config_(std::move(config)), framer_(config_.require_checksum) {}

  /// The geoid model for receivers that give no geoid separation.
  void set_geoid(std::shared_ptr<const GeoidGrid> geoid) { geoid_ = std::move(geoid); }

  void feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, MeasurementSink& sink);
  /// End of input: closes the open epoch and hands over fixes still waiting for
  /// a date, dated from the host clock.
  void flush(MeasurementSink& sink);
  /// After a reconnect: drops a partial sentence (the date and fix state stay).
  void reset() { framer_.reset(); }

  Eigen::Matrix3d covariance_from_dop(FixType fix, double hdop) const;

 private:
  struct UndatedFix {
    TimeNs time_of_day_ns;
    TimeNs t_receive_ns;
    GnssFix fix;
  };

  void on_sentence(const nmea::Sentence& sentence, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_position(const nmea_gps::Decoded<nmea_gps::PositionReport>& d, const nmea::Sentence& s, TimeNs t_receive_ns,
                   MeasurementSink& sink);
  void add_position(const nmea_gps::PositionReport& r, std::string_view tag, TimeNs t_receive_ns,
                    MeasurementSink& sink);
  void on_rmc(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_zda(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_gst(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_gsa(const nmea::Sentence& s);
  void on_vtg(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  void on_true_heading(const nmea::Sentence& s, TimeNs t_receive_ns, MeasurementSink& sink);
  /// A velocity from RMC or VTG; `source` decides whether it is the one in use.
  void emit_velocity(std::string_view source, double speed_kn, std::optional<double> course_deg,
                     std::optional<TimeNs> t_valid_ns, TimeNs t_receive_ns, MeasurementSink& sink);

  /// A sentence of epoch `time_of_day_ns` arrived: the open epoch of another
  /// time closes; returns the epoch to add to, or nullptr for one already
  /// emitted (a sentence that came after its epoch was closed).
  FixEpoch* epoch_at(TimeNs time_of_day_ns, TimeNs t_receive_ns, MeasurementSink& sink);
  void close_epoch(MeasurementSink& sink);
  /// Closes the open epoch if it holds what the stream's epochs hold.
  void close_if_complete(MeasurementSink& sink);
  std::optional<GnssFix> fix_of(const FixEpoch& epoch, MeasurementSink& sink);
  /// The geoid separation for a receiver that gives none.
  std::pair<double, GeoidSource> separation_at(double lat_deg, double lon_deg);

  /// Dates a complete fix and emits it (or keeps it until the date is known).
  void dispatch(UndatedFix fix, MeasurementSink& sink);
  void learn_date(std::int64_t day, TimeNs time_of_day_ns, MeasurementSink& sink);
  /// The UTC time of a time of day, from the known date (advancing it at midnight).
  std::optional<TimeNs> date_time_of_day(TimeNs time_of_day_ns);
  void emit_fix(GnssFix fix, TimeNs t_valid_ns, TimeNs t_receive_ns, MeasurementSink& sink);
  void report_fix_type(FixType fix, MeasurementSink& sink);

  NmeaGpsConfig config_;
  nmea::Framer framer_;
  std::shared_ptr<const GeoidGrid> geoid_;
  std::vector<std::string_view> fields_;
  std::optional<std::int64_t> day_;  ///< days since the epoch of the last dated time
  TimeNs last_time_of_day_ns_ = 0;
  std::deque<UndatedFix> undated_;
  bool warned_host_dating_ = false, warned_no_geoid_ = false, warned_simulation_ = false;
  std::optional<FixType> last_fix_type_;
  std::optional<FixEpoch> epoch_;          ///< being assembled
  std::optional<TimeNs> closed_epoch_ns_;  ///< time of day of the last epoch closed
  /// What the stream's epochs have held: the best position sentence (rank of
  /// nmea_gps::PositionSentence, and whether a combined "GN" one), a GST.
  int best_position_rank_ = 99;
  bool combined_position_ = false;
  bool epochs_have_statistics_ = false;
  std::optional<TimeNs> velocity_epoch_ns_;  ///< time of day of the last velocity emitted
  std::optional<double> last_height_m_;      ///< of the latest 3-D fix: a 2-D fix's placeholder
  std::optional<double> vdop_;               ///< from the latest GSA
  std::string velocity_source_;              ///< "RMC" or "VTG" once chosen
  std::string heading_source_;               ///< "HDT" or "THS" once seen: one heading per epoch
  std::optional<TimeNs> last_epoch_ns_;      ///< time of day of the latest timed sentence
};

}  // namespace sf
