#include "transport/transport.hpp"

#include <chrono>

namespace sf {

TimeNs host_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace sf
