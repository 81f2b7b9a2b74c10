// The linear KF filter plugin: YAML parameters and measurement dispatch.

#include <map>
#include <optional>

#include "heading_filter.hpp"
#include "linear_kf.hpp"
#include "sf/geodesy.hpp"
#include "sf/plugin_export.hpp"

namespace sf {

namespace {

struct PluginConfig {
  LinearKfConfig kf;
  std::optional<HeadingFilterConfig> heading;
};

PluginConfig config_from_yaml(const YamlNode& node) {
  PluginConfig out;
  LinearKfConfig& c = out.kf;
  Params p(node);
  if (YamlNode h = p.at("heading"); h.defined()) {
    Params hp(h);
    HeadingFilterConfig hc;
    if (hp.get("enabled", true)) {
      hc.gyro_noise_rps_rthz = hp.get("gyro_noise_rps_rthz", hc.gyro_noise_rps_rthz, positive);
      hc.gyro_bias_walk_rps2_rthz = hp.get("gyro_bias_walk_rps2_rthz", hc.gyro_bias_walk_rps2_rthz, positive);
      hc.initial_gyro_bias_sigma_rps =
          deg_to_rad(hp.get("initial_gyro_bias_sigma_dps", rad_to_deg(hc.initial_gyro_bias_sigma_rps), positive));
      hc.yaw_rate_noise_rps_rthz = hp.get("yaw_rate_noise_rps_rthz", hc.yaw_rate_noise_rps_rthz, positive);
      if (YamlNode old = hp.at("gate_probability"); old.defined())
        old.fail("renamed: the heading gate is `gates: {heading: …}` beside the other gates");
      out.heading = hc;
    }
    hp.finish();
  }
  c.accel_noise_mps2 = p.get("accel_noise_mps2", c.accel_noise_mps2, positive);
  c.vertical_accel_noise_mps2 = p.get("vertical_accel_noise_mps2", c.vertical_accel_noise_mps2, positive);
  c.initial_velocity_sigma_mps = p.get("initial_velocity_sigma_mps", c.initial_velocity_sigma_mps, positive);
  if (YamlNode origin = p.at("origin"); origin.defined()) {
    Params o(origin);
    c.origin_lla_deg = Eigen::Vector3d(
        o.require<double>("lat_deg", [](const double& v) { return std::abs(v) <= 90 ? "" : "must be in [-90, 90]"; }),
        o.require<double>("lon_deg",
                          [](const double& v) { return std::abs(v) <= 180 ? "" : "must be in [-180, 180]"; }),
        o.get("height_m", 0.0));
    o.finish();
  }
  // The GPS/INS EKF's keys for the same ideas; the old spellings name the new ones.
  if (YamlNode old = p.at("gate_probability"); old.defined())
    old.fail("renamed: `gates: {gps_position: …, gps_velocity: …, heading: …}`, as the GPS/INS EKF's");
  if (YamlNode old = p.at("reset_after_s"); old.defined()) old.fail("renamed: `gps_reset_after_s`");
  if (YamlNode g = p.at("gates"); g.defined()) {
    Params gp(g);
    c.gate_gps_position = gp.get("gps_position", c.gate_gps_position, gate_probability);
    c.gate_gps_velocity = gp.get("gps_velocity", c.gate_gps_velocity, gate_probability);
    const double heading_gate = gp.get("heading", HeadingFilterConfig{}.gate_heading, gate_probability);
    if (out.heading) out.heading->gate_heading = heading_gate;
    gp.finish();
  }
  c.gps_reset_after_s = p.get("gps_reset_after_s", c.gps_reset_after_s, positive);
  c.use_velocity = p.get("use_velocity", c.use_velocity);
  c.dead_reckoning_after_s = p.get("dead_reckoning_after_s", c.dead_reckoning_after_s, positive);
  p.finish();
  return out;
}

}  // namespace

class LinearKfPlugin : public FilterPlugin {
 public:
  explicit LinearKfPlugin(const FilterSetup& setup) : LinearKfPlugin(setup, config_from_yaml(setup.params)) {}

  // One state per fix (accepted or not, so the stream never stalls); velocity
  // updates refine the next one.
  void process(const Measurement& m, FilterContext& context) override {
    if (heading_) {
      if (const auto* imu = m.get_if<ImuSample>(); imu && imu->has_angular_rate) {
        // The first IMU to send rates drives the heading; others are ignored.
        if (gyro_sensor_.empty()) gyro_sensor_ = std::string(m.header.sensor);
        if (m.header.sensor == gyro_sensor_) heading_->gyro(m.header.t_valid_ns, imu->omega_b_rps.z());
        return;
      }
      if (const auto* a = m.get_if<Attitude>()) {
        // A heading is in its sensor's frame (docs/writing-a-plugin.md): less the
        // mounting's yaw it is the bow's (small tilts of the mounting aside).
        const double bow_rad = deg_to_rad(a->heading_true_deg - mounting(m.header.sensor).rpy_deg.z());
        heading_->compass(m.header.t_valid_ns, bow_rad, deg_to_rad(a->sigma_heading_deg));
        return;
      }
    }
    if (const auto* vel = m.get_if<GnssVelocity>()) {
      kf_.update_velocity(m.header.t_valid_ns, vel->v_ned_mps, vel->cov_ned_m2ps2, vel->has_vertical);
      return;
    }
    const auto* fix = m.get_if<GnssFix>();
    if (fix == nullptr || fix->fix == FixType::none) return;
    const auto outcome = kf_.update_position(m.header.t_valid_ns, {fix->lat_deg, fix->lon_deg, fix->height_m},
                                             fix->cov_ned_m2, mounting(m.header.sensor).lever_arm_b_m);
    if (outcome == LinearKf::Outcome::initialised) context.log().info("initialised from the first fix");
    if (outcome == LinearKf::Outcome::reset)
      context.log().warn("fixes rejected repeatedly: position restarted from the fix");
    if (outcome == LinearKf::Outcome::ignored || !context.wants_state(m.header.t_valid_ns)) return;
    if (auto state = kf_.state()) context.publish(with_heading(*state));
  }

  std::optional<FusedState> predict(TimeNs t_ns) const override {
    auto s = kf_.state_at(t_ns);
    if (s) *s = with_heading(*s);
    return s;
  }

  FilterHealthReport health() const override {
    FilterHealthReport r = kf_.health();
    if (heading_)
      for (const auto& h : heading_->health().aiding) r.aiding.push_back(h);
    return r;
  }

  void finish(FilterContext& context) override {
    if (kf_.rejected() > 0)
      context.log().info(std::to_string(kf_.rejected()) + " measurements rejected by the gate, " +
                         std::to_string(kf_.resets()) + " resets");
  }

 private:
  const Mounting& mounting(std::string_view sensor) const {
    static const Mounting kAtTheReferencePoint;
    auto it = mountings_.find(sensor);
    return it == mountings_.end() ? kAtTheReferencePoint : it->second;
  }

  LinearKfPlugin(const FilterSetup& setup, const PluginConfig& config) : kf_(config.kf) {
    if (config.heading) heading_.emplace(*config.heading);
    for (const auto& input : setup.inputs) mountings_.emplace(input.sensor, input.mounting);
  }

  // Adds the heading part's estimate: yaw and its variance (the NED-down attitude
  // error); roll and pitch stay unknown (kAttitudeValid clear).
  FusedState with_heading(FusedState s) const {
    if (!heading_ || !heading_->initialised()) return s;
    const auto [psi, var] = heading_->at(s.t_ns);
    s.q_nb = Eigen::Quaterniond(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()));
    s.rpy_deg = {0.0, 0.0, std::fmod(rad_to_deg(psi) + 360.0, 360.0)};
    s.cov(8, 8) = var;
    s.status |= kHeadingValid;
    return s;
  }

  LinearKf kf_;
  std::optional<HeadingFilter> heading_;
  std::string gyro_sensor_;
  std::map<std::string, Mounting, std::less<>> mountings_;
};

}  // namespace sf

SF_FILTER_PLUGIN("linear_kf", sf::LinearKfPlugin)
