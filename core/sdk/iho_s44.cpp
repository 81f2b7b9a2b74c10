#include "sf/iho_s44.hpp"

#include <cmath>
#include <limits>

namespace sf {

double iho_s44_thu_limit_m(IhoOrder order, double depth_m) {
  const double d = std::isnan(depth_m) || depth_m < 0 ? 0.0 : depth_m;
  switch (order) {
    case IhoOrder::exclusive: return 1.0;
    case IhoOrder::special: return 2.0;
    case IhoOrder::order_1: return 5.0 + 0.05 * d;
    case IhoOrder::order_2: return 20.0 + 0.10 * d;
    case IhoOrder::none: break;
  }
  return std::numeric_limits<double>::infinity();
}

IhoOrder iho_s44_order(double h95_m, double depth_m) {
  if (std::isnan(h95_m)) return IhoOrder::none;
  for (IhoOrder order : {IhoOrder::exclusive, IhoOrder::special, IhoOrder::order_1, IhoOrder::order_2})
    if (h95_m <= iho_s44_thu_limit_m(order, depth_m)) return order;
  return IhoOrder::none;
}

std::string_view iho_s44_name(IhoOrder order) {
  switch (order) {
    case IhoOrder::exclusive: return "exclusive";
    case IhoOrder::special: return "special";
    case IhoOrder::order_1: return "1a/1b";
    case IhoOrder::order_2: return "2";
    case IhoOrder::none: break;
  }
  return "none";
}

}  // namespace sf
