#include "dds/water_quality_topic.hpp"

#include "sf/iho_s44.hpp"

namespace sf {

msg::WaterQualitySample to_message(const GeoreferencedSample& s, const std::string& vessel) {
  msg::WaterQualitySample m;
  m.vessel(vessel);
  m.sensor(s.sensor);
  m.seq(s.seq);
  m.t_ns(s.t_ns);
  m.lat_deg(s.lat_deg);
  m.lon_deg(s.lon_deg);
  m.height_m(s.height_m);
  m.sigma_north_m(s.sigma_north_m);
  m.sigma_east_m(s.sigma_east_m);
  m.sigma_down_m(s.sigma_down_m);
  m.h95_m(s.h95_m);
  m.v95_m(s.v95_m);
  m.iho_s44_order(std::string(iho_s44_name(iho_s44_order_of(s))));
  m.flags(s.flags);
  m.filter(s.filter);
  for (const auto& p : s.parameters) {
    msg::WaterQualityParameter q;
    q.name(p.name);
    q.unit(p.unit);
    q.value(p.value);
    m.parameters().push_back(q);
  }
  return m;
}

GeoreferencedSample from_message(const msg::WaterQualitySample& m) {
  GeoreferencedSample s;
  s.sensor = m.sensor();
  s.seq = m.seq();
  s.t_ns = m.t_ns();
  s.lat_deg = m.lat_deg();
  s.lon_deg = m.lon_deg();
  s.height_m = m.height_m();
  s.sigma_north_m = m.sigma_north_m();
  s.sigma_east_m = m.sigma_east_m();
  s.sigma_down_m = m.sigma_down_m();
  s.h95_m = m.h95_m();
  s.v95_m = m.v95_m();
  s.flags = m.flags();
  s.filter = m.filter();
  for (const auto& q : m.parameters()) s.parameters.push_back({q.name(), q.unit(), q.value()});
  return s;
}

}  // namespace sf
