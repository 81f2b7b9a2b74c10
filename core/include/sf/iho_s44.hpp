#pragma once
/// \file
/// The IHO S-44 orders of survey (6th edition, 2020, table 1) a horizontal
/// uncertainty meets: the total horizontal uncertainty (THU, at 95 %) each
/// order allows, of which the first two are fixed and the others grow with the
/// depth:
///
/// | order | THU limit (95 %) |
/// |---|---|
/// | Exclusive | 1 m |
/// | Special | 2 m |
/// | 1a and 1b | 5 m + 5 % of the depth |
/// | 2 | 20 m + 10 % of the depth |

#include <string_view>

namespace sf {

enum class IhoOrder { exclusive, special, order_1, order_2, none };

/// The THU limit of an order at a depth (m; NaN or negative: none known, the
/// depth-dependent part is then left out, the strictest reading). Infinite for
/// `none`.
double iho_s44_thu_limit_m(IhoOrder order, double depth_m);

/// The most stringent order whose limit holds `h95_m` (a 95 % horizontal
/// radius, as FusedState and the survey records carry); `none` beyond order 2
/// and for NaN.
IhoOrder iho_s44_order(double h95_m, double depth_m);

/// "exclusive", "special", "1a/1b", "2" or "none": the survey database's column.
std::string_view iho_s44_name(IhoOrder order);

}  // namespace sf
