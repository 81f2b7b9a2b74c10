#pragma once
// The QoS a seafuse topic is written and read with (a light header: the vessel
// file's reader uses it without pulling in Fast DDS).

namespace sf {

struct TopicQos {
  bool reliable = false;
  int history_depth = 10;
  /// Keep the history for subscribers that join later (writer and reader must both ask).
  bool transient_local = false;
  /// A sample is promised at least this often (0: no promise); a reader that asks
  /// for a shorter deadline does not match.
  double deadline_ms = 0;
  /// A sample not yet delivered this long after it was written is dropped (0: never).
  double lifespan_ms = 0;
};

}  // namespace sf
