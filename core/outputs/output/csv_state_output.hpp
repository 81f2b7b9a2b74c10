#pragma once

#include <filesystem>
#include <fstream>

#include "output/output.hpp"

namespace sf {

/// Fused states as CSV, one row per state, with a header row naming each column
/// and its unit. Opens (creating folders) at construction, so a bad path fails
/// start-up.
class CsvStateOutput : public Output {
 public:
  explicit CsvStateOutput(std::filesystem::path path);
  void on_state(const FusedState& state) override;
  void flush() override { out_.flush(); }
  std::string describe() const override { return "csv " + path_.string(); }

  static const char* header();

 private:
  std::filesystem::path path_;
  std::ofstream out_;
};

/// Fused states and/or raw measurements as JSON lines.
class JsonLinesOutput : public Output {
 public:
  JsonLinesOutput(std::filesystem::path path, bool measurements);
  void on_state(const FusedState& state) override;
  void on_measurement(const Measurement& measurement) override;
  bool wants_measurements() const override { return measurements_; }
  void flush() override { out_.flush(); }
  std::string describe() const override { return "jsonl " + path_.string(); }

 private:
  std::filesystem::path path_;
  bool measurements_;
  std::ofstream out_;
};

}  // namespace sf
