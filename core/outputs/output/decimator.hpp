#pragma once
// Decimation by data time: at most `rate_hz` samples per second per key (a
// filter, a sensor), so a replay and a live run publish the same samples.

#include <map>
#include <string>
#include <string_view>

#include "sf/time.hpp"

namespace sf {

class Decimator {
 public:
  explicit Decimator(double rate_hz) : period_ns_(rate_hz > 0 ? static_cast<TimeNs>(1e9 / rate_hz) : 0) {}

  /// True when the sample at `t_ns` of `key` is to be published.
  bool admit(std::string_view key, TimeNs t_ns) {
    if (period_ns_ == 0) return true;
    auto it = last_ns_.find(key);
    if (it == last_ns_.end()) {
      last_ns_.emplace(std::string(key), t_ns);
      return true;
    }
    if (!due(it->second, t_ns)) return false;
    it->second = t_ns;
    return true;
  }
  /// What admit() would answer, without taking the sample.
  bool would_admit(std::string_view key, TimeNs t_ns) const {
    if (period_ns_ == 0) return true;
    const auto it = last_ns_.find(key);
    return it == last_ns_.end() || due(it->second, t_ns);
  }

 private:
  // A sample stream at exactly the output rate jitters by a few µs: allow 0.1 %
  // of a period early. Time going backwards (a restarted source) starts afresh.
  bool due(TimeNs last_ns, TimeNs t_ns) const {
    return t_ns - last_ns >= period_ns_ - period_ns_ / 1000 || t_ns < last_ns;
  }

  TimeNs period_ns_;
  std::map<std::string, TimeNs, std::less<>> last_ns_;
};

}  // namespace sf
