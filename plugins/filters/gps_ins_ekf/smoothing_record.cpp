#include "smoothing_record.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sf::ins {

namespace {

// Record layout, in doubles after an int64 time and an int64 word: the state
// (22), then per kind what it adds. Symmetric matrices keep their upper triangle.
constexpr int kStateWords = 22;
constexpr int kSymmetricWords = kErrorStates * (kErrorStates + 1) / 2;
constexpr int kEpochWords = kStateWords + kErrorStates + 2 * kSymmetricWords + 9 * kErrorStates;
constexpr std::size_t kEpochBytes = 16 + 8 * kEpochWords;
constexpr std::size_t kSampleBytes = 16 + 8 * kStateWords;
constexpr char kEpochsMagic[8] = {'S', 'F', 'R', 'T', 'S', 'E', '1', '\n'};
constexpr char kSamplesMagic[8] = {'S', 'F', 'R', 'T', 'S', 'S', '1', '\n'};

double* pack_state(const NavState& x, double* out) {
  *out++ = x.q_nb.w();
  for (const double v : x.q_nb.vec()) *out++ = v;
  for (const Vector3* v : {&x.p_llh, &x.v_ned_mps, &x.bias_gyro_rps, &x.bias_accel_mps2, &x.scale_gyro, &x.scale_accel})
    for (int i = 0; i < 3; ++i) *out++ = (*v)[i];
  return out;
}

const double* unpack_state(const double* in, NavState& x) {
  x.q_nb = Eigen::Quaterniond(in[0], in[1], in[2], in[3]);
  in += 4;
  for (Vector3* v : {&x.p_llh, &x.v_ned_mps, &x.bias_gyro_rps, &x.bias_accel_mps2, &x.scale_gyro, &x.scale_accel})
    for (int i = 0; i < 3; ++i) (*v)[i] = *in++;
  return in;
}

double* pack_symmetric(const ErrorMatrix& P, double* out) {
  for (int j = 0; j < kErrorStates; ++j)
    for (int i = 0; i <= j; ++i) *out++ = P(i, j);
  return out;
}

const double* unpack_symmetric(const double* in, ErrorMatrix& P) {
  for (int j = 0; j < kErrorStates; ++j)
    for (int i = 0; i <= j; ++i) P(i, j) = P(j, i) = *in++;
  return in;
}

void put_header(unsigned char* bytes, TimeNs t, std::int64_t word) {
  std::memcpy(bytes, &t, 8);
  std::memcpy(bytes + 8, &word, 8);
}

void get_header(const unsigned char* bytes, TimeNs& t, std::int64_t& word) {
  std::memcpy(&t, bytes, 8);
  std::memcpy(&word, bytes + 8, 8);
}

std::runtime_error file_error(const std::filesystem::path& path, const char* what) {
  return std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

}  // namespace

std::filesystem::path epochs_path(const std::filesystem::path& base) { return base.string() + ".epochs"; }
std::filesystem::path samples_path(const std::filesystem::path& base) { return base.string() + ".samples"; }

// ---------------------------------------------------------------- writing

struct SmoothingRecordWriter::File {
  File(const std::filesystem::path& p, const char (&magic)[8]) : path(p), f(std::fopen(p.c_str(), "wb")) {
    if (f == nullptr) throw file_error(path, "cannot create the smoother's record");
    std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
    write(magic, sizeof magic);
  }
  ~File() {
    if (f != nullptr) std::fclose(f);
  }
  void write(const void* data, std::size_t n) {
    if (std::fwrite(data, 1, n, f) != n) throw file_error(path, "cannot write the smoother's record");
  }
  std::filesystem::path path;
  std::FILE* f;
};

SmoothingRecordWriter::SmoothingRecordWriter(const std::filesystem::path& base)
    : epochs_file_(std::make_unique<File>(epochs_path(base), kEpochsMagic)),
      samples_file_(std::make_unique<File>(samples_path(base), kSamplesMagic)) {}

SmoothingRecordWriter::~SmoothingRecordWriter() = default;

void SmoothingRecordWriter::write(const SmoothingEpoch& e) {
  std::array<unsigned char, kEpochBytes> bytes;
  put_header(bytes.data(), e.t_ns, e.segment_start ? 1 : 0);
  std::array<double, kEpochWords> words;
  double* out = pack_state(e.x_post, words.data());
  for (int i = 0; i < kErrorStates; ++i) *out++ = e.dx[i];
  out = pack_symmetric(e.P_prior, out);
  out = pack_symmetric(e.P_post, out);
  for (int j = 0; j < kErrorStates; ++j)
    for (int i = 0; i < 9; ++i) *out++ = e.phi(i, j);
  std::memcpy(bytes.data() + 16, words.data(), 8 * kEpochWords);
  epochs_file_->write(bytes.data(), bytes.size());
  ++epochs_;
}

void SmoothingRecordWriter::write(const SmoothingSample& s) {
  std::array<unsigned char, kSampleBytes> bytes;
  put_header(bytes.data(), s.t_ns, s.epoch);
  std::array<double, kStateWords> words;
  pack_state(s.x, words.data());
  std::memcpy(bytes.data() + 16, words.data(), 8 * kStateWords);
  samples_file_->write(bytes.data(), bytes.size());
}

void SmoothingRecordWriter::flush() {
  for (File* file : {epochs_file_.get(), samples_file_.get()})
    if (std::fflush(file->f) != 0) throw file_error(file->path, "cannot write the smoother's record");
}

// ---------------------------------------------------------------- reading

struct SmoothingRecordReader::File {
  File(const std::filesystem::path& p, const char (&magic)[8], std::size_t record_bytes)
      : path(p), f(std::fopen(p.c_str(), "rb")) {
    if (f == nullptr) throw file_error(path, "cannot open the smoother's record");
    std::setvbuf(f, nullptr, _IOFBF, 1 << 20);
    char head[8];
    if (std::fread(head, 1, 8, f) != 8 || std::memcmp(head, magic, 8) != 0)
      throw std::runtime_error(path.string() + ": not a smoother's record of this version");
    // A record cut short (the survey's power cut, a full disk) ends with part
    // of a record: the whole ones before it are read, the part is reported.
    const auto size = std::filesystem::file_size(path) - 8;
    count = static_cast<std::int64_t>(size / record_bytes);
    if (size % record_bytes != 0)
      truncation = path.string() + ": cut short: " + std::to_string(size % record_bytes) +
                   " bytes of a record left out at byte offset " + std::to_string(8 + size - size % record_bytes);
  }
  ~File() { std::fclose(f); }
  void read_at(std::int64_t index, std::size_t record_bytes, std::size_t n, unsigned char* out) {
    if (fseeko(f, static_cast<off_t>(8 + index * record_bytes), SEEK_SET) != 0 ||
        std::fread(out, record_bytes, n, f) != n)
      throw file_error(path, "cannot read the smoother's record");
  }
  std::filesystem::path path;
  std::FILE* f;
  std::int64_t count = 0;
  std::string truncation;
};

SmoothingRecordReader::SmoothingRecordReader(const std::filesystem::path& base)
    : epochs_file_(std::make_unique<File>(epochs_path(base), kEpochsMagic, kEpochBytes)),
      samples_file_(std::make_unique<File>(samples_path(base), kSamplesMagic, kSampleBytes)),
      epoch_count_(epochs_file_->count),
      sample_count_(samples_file_->count) {
  for (const File* file : {epochs_file_.get(), samples_file_.get()})
    if (!file->truncation.empty()) truncations_.push_back(file->truncation);
}

SmoothingRecordReader::~SmoothingRecordReader() = default;

const SmoothingEpoch& SmoothingRecordReader::epoch(std::int64_t i) {
  if (i < 0 || i >= epoch_count_) throw std::out_of_range("smoother's record: no epoch " + std::to_string(i));
  if (block_first_ < 0 || i < block_first_ || i >= block_first_ + static_cast<std::int64_t>(block_.size())) {
    // The backward pass walks down: the block read ends at i.
    constexpr std::int64_t kBlock = 256;
    const std::int64_t first = std::max<std::int64_t>(0, i - kBlock + 1);
    const auto n = static_cast<std::size_t>(std::min(kBlock, epoch_count_ - first));
    std::vector<unsigned char> bytes(n * kEpochBytes);
    epochs_file_->read_at(first, kEpochBytes, n, bytes.data());
    block_.resize(n);
    std::array<double, kEpochWords> words;
    for (std::size_t k = 0; k < n; ++k) {
      const unsigned char* record = bytes.data() + k * kEpochBytes;
      SmoothingEpoch& e = block_[k];
      std::int64_t flags = 0;
      get_header(record, e.t_ns, flags);
      e.segment_start = (flags & 1) != 0;
      std::memcpy(words.data(), record + 16, 8 * kEpochWords);
      const double* in = unpack_state(words.data(), e.x_post);
      for (int j = 0; j < kErrorStates; ++j) e.dx[j] = *in++;
      in = unpack_symmetric(in, e.P_prior);
      in = unpack_symmetric(in, e.P_post);
      for (int j = 0; j < kErrorStates; ++j)
        for (int r = 0; r < 9; ++r) e.phi(r, j) = *in++;
    }
    block_first_ = first;
  }
  return block_[static_cast<std::size_t>(i - block_first_)];
}

bool SmoothingRecordReader::next_sample(SmoothingSample& s) {
  std::array<unsigned char, kSampleBytes> bytes;
  if (std::fread(bytes.data(), 1, bytes.size(), samples_file_->f) != bytes.size()) return false;
  get_header(bytes.data(), s.t_ns, s.epoch);
  std::array<double, kStateWords> words;
  std::memcpy(words.data(), bytes.data() + 16, 8 * kStateWords);
  unpack_state(words.data(), s.x);
  return true;
}

// ---------------------------------------------------------------- recording

SmoothingRecorder::SmoothingRecorder(const std::filesystem::path& base, double max_epoch_interval_s,
                                     double sample_interval_s)
    : writer_(base),
      max_epoch_interval_ns_(seconds_to_ns(max_epoch_interval_s)),
      sample_interval_ns_(seconds_to_ns(sample_interval_s)) {}

void SmoothingRecorder::restart(ErrorStateKf& kf) {
  epoch_ = SmoothingEpoch{};
  epoch_.t_ns = now_ns_;
  epoch_.segment_start = true;
  epoch_.x_post = kf.x();
  epoch_.P_prior = epoch_.P_post = kf.P();
  kf.take_transition();
  writer_.write(epoch_);
  ++epochs_begun_;
  started_ = true;
}

void SmoothingRecorder::before_update(ErrorStateKf& kf) {
  if (!started_ || open_) return;
  epoch_.t_ns = now_ns_;
  epoch_.segment_start = false;
  epoch_.dx.setZero();
  epoch_.P_prior = kf.P();
  epoch_.phi = kf.take_transition();
  open_ = true;
  ++epochs_begun_;
}

void SmoothingRecorder::after_update(const ErrorVector& dx) {
  if (open_) epoch_.dx += dx;
}

void SmoothingRecorder::before_propagation(const ErrorStateKf& kf) { close_epoch(kf); }

void SmoothingRecorder::close_epoch(const ErrorStateKf& kf) {
  if (!open_) return;
  // Whatever followed the updates at this time (a covariance repair, an
  // inflation) is part of the posterior the next step starts from.
  epoch_.x_post = kf.x();
  epoch_.P_post = kf.P();
  writer_.write(epoch_);
  open_ = false;
}

void SmoothingRecorder::after_propagation(ErrorStateKf& kf) {
  if (!started_ || open_ || now_ns_ - epoch_.t_ns < max_epoch_interval_ns_) return;
  epoch_.t_ns = now_ns_;
  epoch_.segment_start = false;
  epoch_.dx.setZero();
  epoch_.x_post = kf.x();
  epoch_.P_prior = epoch_.P_post = kf.P();
  epoch_.phi = kf.take_transition();
  writer_.write(epoch_);
  ++epochs_begun_;
}

void SmoothingRecorder::on_sample(TimeNs t_ns, const NavState& x) {
  if (!started_ || (sampled_ && t_ns - last_sample_ns_ < sample_interval_ns_)) return;
  writer_.write(SmoothingSample{t_ns, epochs_begun_ - 1, x});
  last_sample_ns_ = t_ns;
  sampled_ = true;
}

void SmoothingRecorder::finish(const ErrorStateKf& kf) {
  close_epoch(kf);
  writer_.flush();
}

}  // namespace sf::ins
