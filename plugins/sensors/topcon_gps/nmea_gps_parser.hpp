#pragma once
// NMEA 0183 GPS sentences → GNSS fixes and velocities (protocols.md §A). Pure:
// bytes and receive times in, measurements and error reports out through the
// SensorContext; no I/O, no clock.
//
// GGA gives the fix. Its covariance comes from the receiver's own error
// statistics (GST) when the stream carries them, else from HDOP (and GSA's
// VDOP) times a UERE per fix type. Once GST has been seen, each fix waits for
// the GST of its epoch (released by it, or by the first sentence of a later
// epoch). RMC or VTG give the velocity: whichever of the two arrives first is
// used from then on, so one velocity is never fused twice. RMC and ZDA give
// the date. A dual-antenna receiver's HDT (or THS) gives the heading of its
// antenna baseline, as an Attitude measurement dated like VTG.

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sf/nmea.hpp"
#include "sf/sensor_plugin.hpp"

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
  /// Used only when GGA leaves the geoid separation empty.
  double geoid_separation_m = 0.0;
  bool require_checksum = true;
  /// Fixes waiting for a date (from RMC or ZDA) before the host clock dates them.
  std::size_t max_undated_fixes = 20;
  /// Where velocity comes from: "auto" (the first of RMC or VTG seen), "RMC", "VTG",
  /// or "none".
  std::string velocity_from = "auto";
  /// 1σ of a dual-antenna heading (HDT/THS): about 0.2° / baseline in metres.
  double sigma_heading_deg = 0.2;
};

class NmeaGpsParser {
 public:
  explicit NmeaGpsParser(NmeaGpsConfig config) : config_(config), framer_(config.require_checksum) {}

  void feed(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context);
  /// Hands over fixes still waiting for a date (end of input), dated from the host clock.
  void flush(SensorContext& context);
  /// After a reconnect: drops a partial sentence (the date and fix state stay).
  void reset() { framer_.reset(); }

  Eigen::Matrix3d covariance_from_dop(FixType fix, double hdop) const;

 private:
  struct UndatedFix {
    TimeNs time_of_day_ns;
    TimeNs t_receive_ns;
    GnssFix fix;
  };
  struct ErrorStatistics {  // one GST
    TimeNs time_of_day_ns;
    Eigen::Matrix3d cov_ned_m2;
  };

  void on_sentence(const nmea::Sentence& sentence, TimeNs t_receive_ns, SensorContext& context);
  void on_gga(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context);
  void on_rmc(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context);
  void on_zda(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context);
  void on_gst(const nmea::Sentence& s, SensorContext& context);
  void on_gsa(const nmea::Sentence& s);
  void on_vtg(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context);
  void on_true_heading(const nmea::Sentence& s, TimeNs t_receive_ns, SensorContext& context);
  /// A velocity from RMC or VTG; `source` decides whether it is the one in use.
  void emit_velocity(std::string_view source, double speed_kn, std::optional<double> course_deg,
                     std::optional<TimeNs> t_valid_ns, TimeNs t_receive_ns, SensorContext& context);
  /// A sentence of epoch `time_of_day_ns` arrived: a fix of an earlier epoch that
  /// waits for its GST will not get one.
  void new_epoch(TimeNs time_of_day_ns, SensorContext& context);
  /// Dates a complete fix and emits it (or keeps it until the date is known).
  void dispatch(UndatedFix fix, SensorContext& context);
  void learn_date(std::int64_t day, TimeNs time_of_day_ns, SensorContext& context);
  /// The UTC time of a time of day, from the known date (advancing it at midnight).
  std::optional<TimeNs> date_time_of_day(TimeNs time_of_day_ns);
  void emit_fix(GnssFix fix, TimeNs t_valid_ns, TimeNs t_receive_ns, SensorContext& context);
  void report_fix_type(FixType fix, SensorContext& context);

  NmeaGpsConfig config_;
  nmea::Framer framer_;
  std::vector<std::string_view> fields_;
  std::optional<std::int64_t> day_;  ///< days since the epoch of the last dated time
  TimeNs last_time_of_day_ns_ = 0;
  std::deque<UndatedFix> undated_;
  bool warned_host_dating_ = false;
  std::optional<FixType> last_fix_type_;
  bool gst_seen_ = false;
  std::optional<UndatedFix> awaiting_gst_;
  std::optional<ErrorStatistics> last_gst_;
  std::optional<double> vdop_;  ///< from the latest GSA
  std::string velocity_source_;  ///< "RMC" or "VTG" once chosen
  std::string heading_source_;   ///< "HDT" or "THS" once seen: one heading per epoch
  std::optional<TimeNs> last_epoch_ns_;  ///< time of day of the latest timed sentence
};

}  // namespace sf
