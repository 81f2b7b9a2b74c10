// The IHO S-44 (6th edition) horizontal orders against the standard's table 1.

#include "sf/iho_s44.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace sf {
namespace {

TEST(IhoS44, EachOrdersLimitIsTheStandardsTable) {
  EXPECT_DOUBLE_EQ(iho_s44_thu_limit_m(IhoOrder::exclusive, 40.0), 1.0);
  EXPECT_DOUBLE_EQ(iho_s44_thu_limit_m(IhoOrder::special, 40.0), 2.0);
  EXPECT_DOUBLE_EQ(iho_s44_thu_limit_m(IhoOrder::order_1, 40.0), 5.0 + 0.05 * 40.0);
  EXPECT_DOUBLE_EQ(iho_s44_thu_limit_m(IhoOrder::order_2, 40.0), 20.0 + 0.10 * 40.0);
  // Without a depth, the depth-dependent part is left out: the strictest reading.
  EXPECT_DOUBLE_EQ(iho_s44_thu_limit_m(IhoOrder::order_1, std::nan("")), 5.0);
  EXPECT_DOUBLE_EQ(iho_s44_thu_limit_m(IhoOrder::order_2, -1.0), 20.0);
}

TEST(IhoS44, AnUncertaintyTakesTheStrictestOrderItMeets) {
  EXPECT_EQ(iho_s44_order(0.3, 10.0), IhoOrder::exclusive);
  EXPECT_EQ(iho_s44_order(1.0, 10.0), IhoOrder::exclusive);  // the limit itself meets it
  EXPECT_EQ(iho_s44_order(1.5, 10.0), IhoOrder::special);
  EXPECT_EQ(iho_s44_order(5.4, 10.0), IhoOrder::order_1);  // 5 m + 0.5 m at 10 m
  EXPECT_EQ(iho_s44_order(5.6, 10.0), IhoOrder::order_2);
  EXPECT_EQ(iho_s44_order(5.6, 20.0), IhoOrder::order_1);  // deeper water allows more
  EXPECT_EQ(iho_s44_order(25.0, 40.0), IhoOrder::none);    // beyond 20 m + 4 m
  EXPECT_EQ(iho_s44_order(std::nan(""), 10.0), IhoOrder::none);
  EXPECT_EQ(iho_s44_name(IhoOrder::order_1), "1a/1b");
  EXPECT_EQ(iho_s44_name(IhoOrder::none), "none");
}

}  // namespace
}  // namespace sf
