#pragma once
// outputs.dds of the vessel file: DDS "links" (one participant each: the boat's
// network, the shore radio, …) and the topics each one publishes.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "config/participant_config.hpp"
#include "config/topic_qos.hpp"
#include "sf/params.hpp"

namespace sf {

enum class DdsTopicType {
  state,          ///< sf::msg::FusedState, from a filter
  water_quality,  ///< sf::msg::WaterQualitySample, georeferenced (outputs.survey)
  soundings,      ///< sf::msg::WaterQualitySample holding a georeferenced sounding (the bottom point)
  gnss_fix,       ///< raw measurements, sf::msg::GnssFix …
  gnss_velocity,
  imu,
  attitude,
  depth,          ///< sf::msg::DepthSounding, raw (below the transducer)
  water_speed,    ///< sf::msg::WaterSpeed, a log's speed through the water
  water_current,  ///< sf::msg::WaterCurrent, the water's velocity over ground
  quantity,       ///< sf::msg::Quantity, keyed by vessel, sensor and name
  diagnostics,    ///< sf::msg::SensorDiagnostics and sf::msg::FilterDiagnostics
  ros2_odom,      ///< nav_msgs/Odometry, ENU/FLU, from a filter
  ros2_fix,       ///< sensor_msgs/NavSatFix, from a GNSS sensor (or a filter)
  ros2_imu,       ///< sensor_msgs/Imu, from an IMU (orientation from a filter)
};

std::string_view to_string(DdsTopicType type);

/// A geodetic origin of a local ENU frame (ROS 2 odometry's world frame).
struct GeodeticOrigin {
  double lat_deg = 0, lon_deg = 0, height_m = 0;
};

struct DdsTopicConfig {
  DdsTopicType type = DdsTopicType::state;
  std::string name;
  /// Whose states (state, ros2_odom, ros2_imu orientation, ros2_fix from a filter);
  /// empty on a state topic: every filter (keyed by filter).
  std::string filter;
  /// Whose measurements (raw kinds, ros2_fix, ros2_imu); empty: every sensor of the kind.
  std::string sensor;
  /// Decimation by data time: at most this many samples per second per key; 0: all.
  double rate_hz = 0;
  TopicQos qos;
  /// Diagnostics: how often they are published (wall clock), and how long a
  /// sensor may stay silent before it is "stale".
  double period_s = 1;
  double stale_after_s = 2;
  // ROS 2 mirrors
  std::string frame_id;
  std::string child_frame_id;
  std::optional<GeodeticOrigin> origin;  ///< ros2_odom; none: the first state's position
};

struct DdsLinkConfig {
  std::string name;
  enum class Profile { boat, shore } profile = Profile::boat;
  DdsParticipantOptions participant;
  std::vector<DdsTopicConfig> topics;

  const DdsTopicConfig* find(DdsTopicType type) const {
    for (const auto& t : topics)
      if (t.type == type) return &t;
    return nullptr;
  }
};

/// The participant keys of a link (profile, domain, interfaces, peers,
/// peer_participants, shared_memory, max_bytes_per_s, discovery_servers, security,
/// profiles_file) from `p` into `o`; returns the profile. The shore station's file
/// reads its participant with the same keys and defaults.
DdsLinkConfig::Profile read_link_participant(Params& p, const YamlNode& node, const std::filesystem::path& base_dir,
                                             DdsParticipantOptions& o);

/// Reads outputs.dds: a list of links. `vessel` makes the default topic names;
/// `filters` and `sensors` are the vessel's names, for checking references.
std::vector<DdsLinkConfig> read_dds_links(YamlNode node, const std::filesystem::path& base_dir,
                                          const std::string& vessel, const std::vector<std::string>& filters,
                                          const std::vector<std::string>& sensors);

}  // namespace sf
