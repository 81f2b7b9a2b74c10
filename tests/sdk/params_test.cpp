#include <gtest/gtest.h>

#include <limits>

#include "sf/params.hpp"

namespace sf {
namespace {

YamlNode parse(const std::string& text) { return YamlNode{YAML::Load(text), "p.yaml", "params"}; }

// Runs `f` and returns the ConfigError's what(), or "" if nothing was thrown.
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, ReadsValuesAndDefaults) {
  Params p(parse("sigma_m: 2.5\nname: gps\nlist: [1, 2, 3]\n"));
  EXPECT_EQ(p.get("sigma_m", 1.0), 2.5);
  EXPECT_EQ(p.get<std::string>("name", ""), "gps");
  EXPECT_EQ(p.get<Eigen::Vector3d>("list", Eigen::Vector3d::Zero()), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.get("absent", 7), 7);
  EXPECT_NO_THROW(p.finish());
}

TEST(Params, RangeOneOfAndDelayChecksNameTheRule) {
  const auto error = [](const std::string& yaml, auto read) {
    return error_of([&] {
      Params p(parse(yaml));
      read(p);
    });
  };
  EXPECT_EQ(error("h: 15", [](Params& p) { p.get("h", 0.0, in_range(-14, 14, "hours")); }),
            "p.yaml:1:4: params.h: must be within [-14, 14] hours (got 15)");
  // (A non-finite number never reaches a check: reading it fails first.)
  EXPECT_EQ(error("h: .nan", [](Params& p) { p.get("h", 0.0, in_range(-14, 14)); }),
            "p.yaml:1:4: params.h: expected a finite number, got '.nan'");
  EXPECT_EQ(in_range(-14, 14)(std::numeric_limits<double>::quiet_NaN()), "must be within [-14, 14] (got nan)");
  EXPECT_EQ(error("h: -14", [](Params& p) { p.get("h", 0.0, in_range(-14, 14)); }), "");
  EXPECT_EQ(error("v: VGT",
                  [](Params& p) {
                    p.get<std::string>("v", "", one_of({"auto", "RMC", "VTG", "none"}));
                  }),
            "p.yaml:1:4: params.v: must be auto, RMC, VTG or none (got 'VGT'; did you mean 'VTG'?)");
  EXPECT_EQ(error("v: sonar",
                  [](Params& p) {
                    p.get<std::string>("v", "", one_of({"receive", "sonde"}));
                  }),
            "p.yaml:1:4: params.v: must be receive or sonde (got 'sonar'; did you mean 'sonde'?)");
  EXPECT_EQ(error("v: gps",
                  [](Params& p) {
                    p.get<std::string>("v", "", one_of({"receive", "sonde"}));
                  }),
            "p.yaml:1:4: params.v: must be receive or sonde (got 'gps')");
  EXPECT_EQ(error("d: -1", [](Params& p) { p.get("d", 0.0, delay_ms); }), "p.yaml:1:4: params.d: must not be negative");
  EXPECT_EQ(error("d: 86400000", [](Params& p) { p.get("d", 0.0, delay_ms); }),
            "p.yaml:1:4: params.d: must be less than a day (86400000 ms)");
  EXPECT_EQ(delay_s(std::numeric_limits<double>::quiet_NaN()), "must not be negative");
  EXPECT_EQ(error("d: 86399.9", [](Params& p) { p.get("d", 0.0, delay_s); }), "");
}

TEST(Params, UnknownKeyNamesLineColumnAndSuggests) {
  const std::string e = error_of([] {
    Params p(parse("sigma_m: 2.5\n  # comment\nsigam_m: 3\n"));
    p.get("sigma_m", 1.0);
    p.get("gate", 0.5);
    p.finish();
  });
  EXPECT_EQ(e, "p.yaml:3:1: params: unknown key 'sigam_m' (did you mean 'sigma_m'?)");
}

TEST(Params, WrongTypeNamesTheValue) {
  const std::string e = error_of([] {
    Params p(parse("sigma_m: abc\n"));
    p.get("sigma_m", 1.0);
  });
  EXPECT_EQ(e, "p.yaml:1:10: params.sigma_m: expected a finite number, got 'abc'");
}

TEST(Params, MissingRequiredKey) {
  const std::string e = error_of([] {
    Params p(parse("other: 1\n"));
    p.require<int>("port");
  });
  EXPECT_EQ(e, "p.yaml:1:1: params: missing required key 'port'");
}

TEST(Params, ChecksConstraints) {
  const std::string e = error_of([] {
    Params p(parse("sigma_m: -1\n"));
    p.get("sigma_m", 1.0, positive);
  });
  EXPECT_EQ(e, "p.yaml:1:10: params.sigma_m: must be greater than 0");
}

TEST(Params, ListOfWrongLength) {
  const std::string e = error_of([] {
    Params p(parse("lever_arm_m: [1, 2]\n"));
    p.get<Eigen::Vector3d>("lever_arm_m", Eigen::Vector3d::Zero());
  });
  EXPECT_EQ(e, "p.yaml:1:14: params.lever_arm_m: expected a list of 3 numbers, got 2");
}

TEST(Params, ClosestMatch) {
  const std::vector<std::string> keys{"lever_arm_m", "rpy_deg"};
  EXPECT_EQ(closest_match("lever_arm", keys), "lever_arm_m");
  EXPECT_EQ(closest_match("rpy_dg", keys), "rpy_deg");
  EXPECT_EQ(closest_match("baud_rate", keys), "");
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

}  // namespace
}  // namespace sf
