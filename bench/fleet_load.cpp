// A fleet's water-quality samples on DDS, for the collector's benchmark
// (scripts/bench-collect): V vessels, each its own participant on loopback
// UDP (no shared memory: a radio link is a network), publishing georeferenced
// samples of eight parameters on seafuse/<vessel>/water_quality with the
// vessels' QoS (reliable, transient local), at a given rate or as fast as the
// readers take them. Prints what it published and how long it took.
//
//   fleet_load --domain D --vessels V --count N [--rate HZ] [--prefix NAME] [--linger S]

#include <fmt/format.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.hpp"
#include "dds/water_quality_topic.hpp"

namespace sf {
namespace {

struct Args {
  int domain = 0;
  int vessels = 2;
  long count = 1000;   ///< samples per vessel
  double rate_hz = 0;  ///< per vessel; 0: as fast as possible
  std::string prefix = "bench";
  double linger_s = 5;  ///< after the last write, so that reliable delivery completes
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--domain")
      a.domain = std::stoi(v);
    else if (k == "--vessels")
      a.vessels = std::stoi(v);
    else if (k == "--count")
      a.count = std::stol(v);
    else if (k == "--rate")
      a.rate_hz = std::stod(v);
    else if (k == "--prefix")
      a.prefix = v;
    else if (k == "--linger")
      a.linger_s = std::stod(v);
    else
      throw std::runtime_error("fleet_load: unknown option " + k);
  }
  return a;
}

GeoreferencedSample sample(long i, int vessel) {
  GeoreferencedSample s;
  s.sensor = "sonde";
  s.seq = static_cast<std::uint64_t>(i);
  s.t_ns = 1'781'514'000'000'000'000LL + i * 1'000'000'000LL / 10;
  s.lat_deg = 46.45 + 1e-5 * static_cast<double>(i % 1000) + 0.01 * vessel;
  s.lon_deg = 6.60 + 1e-5 * static_cast<double>(i / 1000);
  s.height_m = 372.1;
  s.sigma_north_m = s.sigma_east_m = 0.4;
  s.sigma_down_m = 0.8;
  s.h95_m = 0.98;
  s.v95_m = 1.57;
  s.filter = "ekf";
  const double x = static_cast<double>(i % 600) / 600.0;
  s.parameters = {{"temperature", "degC", 18.0 + x},
                  {"specific_conductance", "uS/cm", 340.0 + 10 * x},
                  {"do_saturation", "%", 93.0 + x},
                  {"do_concentration", "mg/L", 8.8 + 0.1 * x},
                  {"ph", "pH", 8.1},
                  {"turbidity", "NTU", 2.0 + 5 * x},
                  {"depth", "m", 0.6},
                  {"battery", "V", 12.6}};
  return s;
}

int run(const Args& a) {
  struct Vessel {
    std::string id;
    ParticipantPtr participant;
    std::unique_ptr<WaterQualityWriter> writer;
  };
  std::vector<Vessel> fleet;
  for (int v = 0; v < a.vessels; ++v) {
    DdsParticipantOptions o = DdsParticipantOptions::loopback(a.domain);
    o.shared_memory = false;
    o.name = fmt::format("fleet_load/{}", v);
    Vessel vessel{fmt::format("{}_{}", a.prefix, v), make_participant(o), nullptr};
    vessel.writer = std::make_unique<WaterQualityWriter>(*vessel.participant, "seafuse/" + vessel.id + "/water_quality",
                                                         water_quality_qos(100000));
    fleet.push_back(std::move(vessel));
  }
  const auto wait_until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (const auto& v : fleet)
    while (v.writer->matched() == 0 && std::chrono::steady_clock::now() < wait_until)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  for (const auto& v : fleet)
    if (v.writer->matched() == 0) throw std::runtime_error("fleet_load: no collector matched " + v.id);

  const auto start = std::chrono::steady_clock::now();
  for (long i = 0; i < a.count; ++i) {
    if (a.rate_hz > 0)
      std::this_thread::sleep_until(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                std::chrono::duration<double>(static_cast<double>(i) / a.rate_hz)));
    for (int v = 0; v < a.vessels; ++v) fleet[v].writer->write(to_message(sample(i, v), fleet[v].id));
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("published {} samples from {} vessels in {:.3f} s ({:.0f} samples/s)\n", a.count * a.vessels, a.vessels,
             seconds, static_cast<double>(a.count * a.vessels) / seconds);
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::duration<double>(a.linger_s));
  return 0;
}

}  // namespace
}  // namespace sf

int main(int argc, char** argv) {
  try {
    return sf::run(sf::parse(argc, argv));
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}\n", e.what());
    return 1;
  }
}
