// libFuzzer target: the dataset layout's readers (docs/dataset-format.md), as
// `seafuse evaluate` streams them: DatasetReader's time-ordered merge of imu.csv,
// gps.csv, mag.csv and heading.csv, and TruthTrajectory's window over truth.csv.
//
// The input's first byte chooses the file it becomes (its value modulo 5: imu,
// gps, mag, heading, truth); the rest is that file's bytes, and the other files
// are small valid ones. A malformed file is reported with std::runtime_error
// naming it ("…/gps.csv:7: column 'sigma_h_m' (8) …"), which is the documented
// behaviour; any other exception escapes and counts as a failure. What is read
// must come out in time order and keep the SDK's contract (sf/validate.hpp).

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "dataset/dataset_reader.hpp"
#include "evaluation/truth_trajectory.hpp"
#include "fuzz_harness.hpp"
#include "sf/validate.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kFiles[] = {"imu.csv", "gps.csv", "mag.csv", "heading.csv", "truth.csv"};
constexpr const char* kValid[] = {
    "t_s,ax,ay,az,gx,gy,gz\n100.00,0,0,-9.8,0,0,0.01\n100.01,0,0,-9.8,0,0,0.01\n100.02,0,0,-9.8,0,0,0.01\n",
    "t_s,lat_deg,lon_deg,h_m,vn,ve,vd,sigma_h_m,sigma_v_m\n100.0,46.5,6.6,400,1,0,0,1.5,3\n"
    "100.2,46.5000018,6.6,400,1,0,,1.5,3\n",
    "t_s,mx,my,mz\n100.00,22,8.7,-48.8\n100.01,22,8.7,-48.8\n", "t_s,heading_deg,sigma_deg\n100.0,10,1\n100.1,10.5,1\n",
    "t_s,lat_deg,lon_deg,h_m,vn,ve,vd,roll_deg,pitch_deg,yaw_deg\n100.0,46.5,6.6,400,1,0,0,0,0,10\n"
    "100.05,46.50000045,6.6,400,1,0,0,0,0,10\n100.1,46.5000009,6.6,400,1,0,0,0,0,10\n"};

// One dataset folder per file the input may replace, the other files valid and
// written once: an input costs one file write.
class ScratchFolders {
 public:
  ScratchFolders() {
    std::string pattern = (fs::temp_directory_path() / "seafuse-fuzz-XXXXXX").string();
    if (!mkdtemp(pattern.data())) sf::fuzz::fail("cannot create a scratch folder");
    root_ = pattern;
    for (std::size_t replaced = 0; replaced < 5; ++replaced) {
      fs::create_directory(path(replaced));
      for (std::size_t f = 0; f < 5; ++f)
        if (f != replaced) std::ofstream(path(replaced) / kFiles[f], std::ios::binary) << kValid[f];
    }
  }
  ~ScratchFolders() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  void write(std::size_t replaced, const std::uint8_t* data, std::size_t size) const {
    std::ofstream out(path(replaced) / kFiles[replaced], std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fs::path path(std::size_t replaced) const { return root_ / std::to_string(replaced); }

 private:
  fs::path root_;
};

// A malformed file is reported naming one of the dataset's files.
void require_named(const std::runtime_error& e) {
  const std::string what = e.what();
  bool named = false;
  for (const char* f : kFiles) named = named || what.find(f) != std::string::npos;
  sf::fuzz::require(named, "an error that names no file: " + what);
}

void read_streams(const fs::path& folder) {
  const sf::DatasetMapping mapping{"imu", "gps", "imu", "compass"};
  sf::DatasetOptions options;
  options.imu_stamp = sf::DatasetOptions::ImuStamp::start;
  try {
    sf::DatasetReader reader(folder, mapping, options);
    sf::TimeNs last = std::numeric_limits<sf::TimeNs>::min();
    while (auto m = reader.next()) {
      sf::fuzz::require(m->header.t_valid_ns >= last, "measurements out of time order");
      last = m->header.t_valid_ns;
      if (const auto why = sf::contract_violation(*m)) sf::fuzz::fail("a measurement breaks the contract: " + *why);
    }
  } catch (const std::runtime_error& e) {
    require_named(e);
  }
}

void read_truth(const fs::path& folder) {
  try {
    sf::TruthTrajectory truth = sf::TruthTrajectory::open(folder / "truth.csv", 2 * sf::kNsPerSecond);
    // Lookups forward through the span and past both ends, as scoring makes them.
    const sf::TimeNs span = truth.last_ns() - truth.first_ns();
    for (int i = -1; i <= 41; ++i) {
      const auto pose = truth.at(truth.first_ns() + span / 40 * i);
      if (pose) sf::fuzz::require(pose->p_ned_m.allFinite(), "a truth position that is not finite");
    }
    for (auto t = std::optional<sf::TimeNs>(truth.first_ns()); t; t = truth.sample_after(*t)) {
    }
  } catch (const std::runtime_error& e) {
    require_named(e);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const ScratchFolders scratch;
  if (size == 0) return 0;
  const std::size_t replaced = data[0] % 5;
  scratch.write(replaced, data + 1, size - 1);
  if (replaced == 4)
    read_truth(scratch.path(replaced));
  else
    read_streams(scratch.path(replaced));
  return 0;
}
