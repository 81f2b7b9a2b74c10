#pragma once
// What the forward pass keeps for the Rauch–Tung–Striebel smoother
// (rts_smoother.hpp, docs/smoothing.md): at each aiding epoch the state and
// covariance before and after its updates, the correction the updates made and
// the transition from the epoch before; at each IMU sample the state, which
// the smoother corrects. Both go to files as they come (a scratch format of
// this machine's doubles, not for exchange), so that memory stays flat however
// long the survey: the backward pass reads the epochs from the end.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "error_state_kf.hpp"
#include "sf/time.hpp"

namespace sf::ins {

/// One aiding epoch: every update the filter applied at t, or none (an epoch
/// the recorder adds when updates are far apart, so that the smoother's
/// corrections are never interpolated over more than a second or so).
struct SmoothingEpoch {
  TimeNs t_ns = 0;
  bool segment_start = false;            ///< the filter (re)started here: no transition from the epoch before
  NavState x_post;                       ///< after the updates
  ErrorVector dx = ErrorVector::Zero();  ///< Σ K ν of the updates, x_post = x_prior ⊕ dx
  ErrorMatrix P_prior = ErrorMatrix::Identity(), P_post = ErrorMatrix::Identity();
  TransitionRows phi = TransitionRows::Identity();  ///< Φ from the epoch before to this one
};

/// The state at an IMU sample, after the updates of epoch `epoch` and before
/// those of the next.
struct SmoothingSample {
  TimeNs t_ns = 0;
  std::int64_t epoch = 0;
  NavState x;
};

/// Appends epochs to `<base>.epochs` and samples to `<base>.samples`.
class SmoothingRecordWriter {
 public:
  explicit SmoothingRecordWriter(const std::filesystem::path& base);
  ~SmoothingRecordWriter();
  SmoothingRecordWriter(const SmoothingRecordWriter&) = delete;
  SmoothingRecordWriter& operator=(const SmoothingRecordWriter&) = delete;

  void write(const SmoothingEpoch& e);
  void write(const SmoothingSample& s);
  /// Flushes both files (throws std::runtime_error naming the file on failure).
  void flush();
  std::int64_t epochs_written() const { return epochs_; }

 private:
  struct File;
  std::unique_ptr<File> epochs_file_, samples_file_;
  std::int64_t epochs_ = 0;
};

/// Reads a record back: epochs by index (the backward pass goes from the last),
/// samples in order.
class SmoothingRecordReader {
 public:
  explicit SmoothingRecordReader(const std::filesystem::path& base);
  ~SmoothingRecordReader();
  SmoothingRecordReader(const SmoothingRecordReader&) = delete;
  SmoothingRecordReader& operator=(const SmoothingRecordReader&) = delete;

  std::int64_t epochs() const { return epoch_count_; }
  std::int64_t samples() const { return sample_count_; }
  /// Epoch i (0 ≤ i < epochs()); reads ahead backwards in blocks.
  const SmoothingEpoch& epoch(std::int64_t i);
  /// The next sample, or false at the end.
  bool next_sample(SmoothingSample& s);
  /// What was left out of a record cut short (a file, the byte offset of the
  /// part record): empty for a whole one.
  const std::vector<std::string>& truncations() const { return truncations_; }

 private:
  struct File;
  std::unique_ptr<File> epochs_file_, samples_file_;
  std::int64_t epoch_count_ = 0, sample_count_ = 0;
  std::int64_t block_first_ = -1;
  std::vector<SmoothingEpoch> block_;
  std::vector<std::string> truncations_;
};

/// The files of a record with base path `base`.
std::filesystem::path epochs_path(const std::filesystem::path& base);
std::filesystem::path samples_path(const std::filesystem::path& base);

/// Watches the filter's Kalman core and writes the record. The filter calls
/// set_time() at each measurement; close_epoch() before and restart() after
/// the state jumps (alignment, a restart from the GPS, a change of IMU): the
/// smoother's chain is cut there; after_propagation() at each IMU sample whose
/// covariance moved, and on_sample() at each IMU sample.
class SmoothingRecorder : public UpdateObserver {
 public:
  /// `max_epoch_interval_s`: an epoch without update is added once this long
  /// has passed without one; `sample_interval_s`: samples at most this often
  /// (0: every IMU sample).
  SmoothingRecorder(const std::filesystem::path& base, double max_epoch_interval_s, double sample_interval_s);

  void set_time(TimeNs t_ns) { now_ns_ = t_ns; }
  void restart(ErrorStateKf& kf);
  /// Writes the epoch still open, if one is, with kf's state as its posterior.
  void close_epoch(const ErrorStateKf& kf);
  void after_propagation(ErrorStateKf& kf);
  void on_sample(TimeNs t_ns, const NavState& x);
  /// Writes the epoch still open and flushes the files.
  void finish(const ErrorStateKf& kf);

  void before_update(ErrorStateKf& kf) override;
  void after_update(const ErrorVector& dx) override;
  void before_propagation(const ErrorStateKf& kf) override;

 private:
  SmoothingRecordWriter writer_;
  TimeNs max_epoch_interval_ns_, sample_interval_ns_;
  TimeNs now_ns_ = 0;
  SmoothingEpoch epoch_;
  bool open_ = false;
  bool started_ = false;
  std::int64_t epochs_begun_ = 0;  ///< the open one included
  TimeNs last_sample_ns_ = 0;
  bool sampled_ = false;
};

}  // namespace sf::ins
