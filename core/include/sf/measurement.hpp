#pragma once
/// @file
/// Typed, timestamped measurements: what a sensor plugin produces and a filter
/// plugin consumes. Frames and units are in the field names: `_ned` navigation
/// frame (north, east, down), `_b` body frame FRD (bow, starboard, down);
/// heights are above the WGS-84 ellipsoid unless the name says `msl`.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sf/time.hpp"

namespace sf {

/// Fields every measurement carries. The runtime fills `sensor` and `seq`; the
/// plugin fills both times.
struct MeasurementHeader {
  /// The sensor's instance name from the vessel file. Points at the runtime's copy,
  /// valid for as long as the runtime runs.
  std::string_view sensor;
  /// When the measured quantity was true, in the common UTC time base.
  TimeNs t_valid_ns = 0;
  /// Host clock when the bytes that completed this measurement arrived.
  TimeNs t_receive_ns = 0;
  /// Per-sensor sequence number, counting from 0 in the order of emission.
  std::uint64_t seq = 0;
};

/// GNSS fix quality, as in the NMEA GGA quality field.
enum class FixType : std::uint8_t {
  none = 0,
  gps = 1,
  dgps = 2,
  pps = 3,
  rtk_fixed = 4,
  rtk_float = 5,
  dead_reckoning = 6,
  manual = 7,
  simulation = 8,
};

std::string_view to_string(FixType fix);

/// Where a fix's geoid separation (ellipsoidal − MSL height) came from.
enum class GeoidSource : std::uint8_t {
  receiver = 0,    ///< the receiver's own field (GGA/GNS)
  model = 1,       ///< a geoid model (EGM96) at the fix, the receiver giving none
  configured = 2,  ///< the vessel file's value
};

std::string_view to_string(GeoidSource source);

struct GnssFix {
  double lat_deg = 0;
  double lon_deg = 0;
  double height_m = 0;      ///< above the WGS-84 ellipsoid (MSL + geoid separation)
  double height_msl_m = 0;  ///< above mean sea level (the geoid), as the receiver reports
  /// False for a 2-D fix (no altitude: RMC, GLL, a GGA without one): the heights
  /// are then a placeholder and cov_ned_m2(2, 2) is huge; use the horizontal part.
  bool has_height = true;
  GeoidSource geoid = GeoidSource::receiver;
  FixType fix = FixType::none;
  int satellites = 0;
  double hdop = 0;  ///< 0 when the receiver did not send it
  /// Position covariance in NED, m². From the receiver's error statistics when it
  /// sends them (`cov_from_receiver`), else from fix type and HDOP (plugin defaults).
  Eigen::Matrix3d cov_ned_m2 = Eigen::Matrix3d::Identity();
  bool cov_from_receiver = false;
  /// What the plugin assembled the fix from, for people reading a decode (e.g.
  /// "GNGGA GPGST GNGSA"); empty when it does not say.
  std::string sources;
};

struct GnssVelocity {
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  bool has_vertical = false;  ///< false: v_ned_mps.z() is unknown (speed/course only)
  double speed_mps = 0;       ///< horizontal speed over ground
  double course_deg = 0;      ///< course over ground, degrees true, [0, 360)
  Eigen::Matrix3d cov_ned_m2ps2 = Eigen::Matrix3d::Identity();
};

/// An inertial sample. Specific force is what an accelerometer reads: about
/// (0, 0, −9.8) m/s² for a level vehicle at rest (FRD). Angular rate is relative
/// to inertial space (it includes the Earth's rotation).
struct ImuSample {
  Eigen::Vector3d f_b_mps2 = Eigen::Vector3d::Zero();     ///< specific force, body frame
  Eigen::Vector3d omega_b_rps = Eigen::Vector3d::Zero();  ///< angular rate, body frame
  bool has_specific_force = true;                         ///< false: f_b_mps2 is unknown (e.g. GX2 0xCF: rates only)
  bool has_angular_rate = true;
  std::optional<Eigen::Vector3d> mag_b_gauss;  ///< magnetic field, body frame
  /// Orientation body → NED from the device's own filter; its heading refers to
  /// true north only if the plugin applied the declination.
  std::optional<Eigen::Quaterniond> q_nb;
};

/// A heading (and optionally roll and pitch) from a compass or attitude sensor.
struct Attitude {
  double heading_true_deg = 0;  ///< [0, 360), already corrected to true north
  double sigma_heading_deg = 1;
  std::optional<double> roll_deg;
  std::optional<double> pitch_deg;
  double sigma_roll_pitch_deg = 1;
};

struct WaterQualityParameter {
  std::string name;  ///< e.g. "temperature", "specific_conductance"
  std::string unit;  ///< e.g. "degC", "mS/cm"
  double value = 0;
};

struct WaterQualitySample {
  std::vector<WaterQualityParameter> parameters;
};

/// An echo sounder's depth. The beam is taken along the body's down axis, so a
/// rolled or pitched boat sounds a point beside it (the survey georeferencer
/// places it there).
struct DepthSounding {
  double depth_m = 0;  ///< from the transducer to the bottom, along the beam
  double sigma_m = 0;  ///< 1σ of depth_m (resolution, sound-speed error, bottom roughness)
  /// The transducer's depth below the waterline, when the plugin knows it (the
  /// vessel file's draft, a DPT's positive offset or DBS − DBT).
  std::optional<double> draft_m;
};

/// A speed log's speed through the water, in the body frame.
struct WaterSpeed {
  double forward_mps = 0;                  ///< along the bow, + ahead
  std::optional<double> starboard_mps;     ///< across, + to starboard (a dual-axis log)
  double sigma_mps = 0;                    ///< 1σ of each component
  std::optional<double> heading_true_deg;  ///< the heading the log sent with it (VHW), [0, 360)
};

/// The water's velocity over ground (a current meter, an ADCP's bin, a model).
struct WaterCurrent {
  Eigen::Vector3d v_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Matrix3d cov_ned_m2ps2 = Eigen::Matrix3d::Identity();
  std::optional<double> depth_m;  ///< below the surface, where it was measured
};

/// Any other measured quantity, without an SDK change: a name, a unit and one or
/// a few values (a vector's components), each with an optional 1σ. It reaches the
/// survey database (a column per name and unit), DDS and decode like the others;
/// no filter fuses it.
struct Quantity {
  std::string name;            ///< e.g. "turbidity_backscatter"; 1-64 of [a-z0-9_], a letter first
  std::string unit;            ///< e.g. "NTU", "m/s"; at most 32 characters, empty for a ratio
  std::vector<double> values;  ///< at least one, at most kMaxQuantityValues
  std::vector<double> sigmas;  ///< empty, or one 1σ per value
};
inline constexpr std::size_t kMaxQuantityValues = 16;

enum class MeasurementKind : std::uint8_t {
  gnss_fix,
  gnss_velocity,
  imu,
  attitude,
  water_quality,
  depth,
  water_speed,
  water_current,
  quantity,
};
inline constexpr std::size_t kMeasurementKindCount = static_cast<std::size_t>(MeasurementKind::quantity) + 1;

std::string_view to_string(MeasurementKind kind);

/// A survey record rather than navigation: placed by the survey georeferencer at
/// its time of validity whenever it arrives (water quality as samples, depths as
/// soundings, currents and quantities as quantities), so it may arrive after later
/// measurements (a sonde's lagged sensors) and is never dropped as late. A filter
/// that lists such a sensor among its inputs may therefore see it out of time
/// order; navigation kinds reach the filters in time order.
constexpr bool is_survey_record(MeasurementKind kind) {
  return kind == MeasurementKind::water_quality || kind == MeasurementKind::depth ||
         kind == MeasurementKind::water_current || kind == MeasurementKind::quantity;
}

/// One measurement: the common header and one of the typed payloads.
struct Measurement {
  MeasurementHeader header;
  std::variant<GnssFix, GnssVelocity, ImuSample, Attitude, WaterQualitySample, DepthSounding, WaterSpeed, WaterCurrent,
               Quantity>
      data;

  MeasurementKind kind() const { return static_cast<MeasurementKind>(data.index()); }
  template <class T>
  const T* get_if() const {
    return std::get_if<T>(&data);
  }
};

// kind() is the variant's index: the enum and the variant must list the same types in
// the same order, and a type added to one without the other must not compile.
namespace detail {
template <MeasurementKind K, class T>
inline constexpr bool kind_is =
    std::is_same_v<std::variant_alternative_t<static_cast<std::size_t>(K), decltype(Measurement::data)>, T>;
}  // namespace detail
static_assert(std::variant_size_v<decltype(Measurement::data)> == kMeasurementKindCount,
              "MeasurementKind and Measurement::data differ in length");
static_assert(detail::kind_is<MeasurementKind::gnss_fix, GnssFix> &&
                  detail::kind_is<MeasurementKind::gnss_velocity, GnssVelocity> &&
                  detail::kind_is<MeasurementKind::imu, ImuSample> &&
                  detail::kind_is<MeasurementKind::attitude, Attitude> &&
                  detail::kind_is<MeasurementKind::water_quality, WaterQualitySample> &&
                  detail::kind_is<MeasurementKind::depth, DepthSounding> &&
                  detail::kind_is<MeasurementKind::water_speed, WaterSpeed> &&
                  detail::kind_is<MeasurementKind::water_current, WaterCurrent> &&
                  detail::kind_is<MeasurementKind::quantity, Quantity>,
              "MeasurementKind and Measurement::data list the types in another order");

}  // namespace sf
