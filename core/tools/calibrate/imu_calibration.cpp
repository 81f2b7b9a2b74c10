#include "calibrate/imu_calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <stdexcept>

#include "evaluation/csv_reader.hpp"

namespace sf::calibrate {

namespace {

constexpr const char* kAxes[3] = {"x", "y", "z"};

AxisCalibration fit_axis(const std::vector<double>& samples, double dt_s) {
  AxisCalibration a;
  a.curve = overlapping_allan_deviation(samples, dt_s);
  a.terms = fit_noise_terms(a.curve);
  return a;
}

}  // namespace

ImuCalibration calibrate_imu(const ImuRecording& r) {
  const std::vector<double>& times = r.t_s;
  if (times.size() < 1000)
    throw std::runtime_error(r.source + ": " + std::to_string(times.size()) +
                             " samples: an Allan deviation needs a long recording (hours at rest)");
  // The sample interval from the record's span; any interval far from it is a
  // gap, and a gap would be read as noise.
  const double dt = (times.back() - times.front()) / static_cast<double>(times.size() - 1);
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double step = times[i] - times[i - 1];
    if (step > 1.5 * dt || step < 0.5 * dt)
      throw std::runtime_error(fmt::format(
          "{}: t {:.3f} s is {:.4f} s after the sample before, where the recording's mean interval is {:.4f} s: "
          "the Allan deviation needs an unbroken recording at one rate",
          r.where(i), times[i], step, dt));
  }
  ImuCalibration c;
  c.rate_hz = 1.0 / dt;
  c.duration_s = times.back() - times.front();
  c.samples = times.size();
  for (int i = 0; i < 3; ++i) {
    c.gyro[i] = fit_axis(r.axes[i], dt);
    c.accel[i] = fit_axis(r.axes[3 + i], dt);
  }
  return c;
}

ImuCalibration calibrate_imu_csv(const std::filesystem::path& imu_csv) {
  CsvReader in(imu_csv, {"t_s", "ax", "ay", "az", "gx", "gy", "gz"});
  const int t_col = in.column("t_s");
  const int cols[6] = {in.column("gx"), in.column("gy"), in.column("gz"),
                       in.column("ax"), in.column("ay"), in.column("az")};
  ImuRecording r;
  r.source = imu_csv.string();
  while (in.next()) {
    in.require({t_col, cols[0], cols[1], cols[2], cols[3], cols[4], cols[5]}, "a static recording needs every axis");
    std::array<double, 6> values;
    for (int i = 0; i < 6; ++i) values[i] = in.at(cols[i]);
    r.add(in.time_s(t_col), values);
    r.lines.push_back(in.line());
  }
  return calibrate_imu(r);
}

std::string imu_noise_yaml(const ImuCalibration& c) {
  auto largest = [](const std::array<AxisCalibration, 3>& axes, double NoiseTerms::*term) {
    double v = 0;
    for (const auto& a : axes) v = std::max(v, a.terms.*term);
    return v;
  };
  std::string out = fmt::format(
      "# From {:.1f} h at rest, {:.0f} Hz ({} samples): the Allan deviation's fit per axis\n"
      "# (docs/imu-calibration.md); the filter takes the largest axis for all three.\n",
      c.duration_s / 3600.0, c.rate_hz, c.samples);
  for (int i = 0; i < 3; ++i)
    out += fmt::format("#   gyro {}:  N {:.3e} rad/s/√Hz  K {:.3e} rad/s²/√Hz  B {:.3e} rad/s\n", kAxes[i],
                       c.gyro[i].terms.white, c.gyro[i].terms.random_walk, c.gyro[i].terms.bias_instability);
  for (int i = 0; i < 3; ++i)
    out += fmt::format("#   accel {}: N {:.3e} m/s²/√Hz  K {:.3e} m/s³/√Hz  B {:.3e} m/s²\n", kAxes[i],
                       c.accel[i].terms.white, c.accel[i].terms.random_walk, c.accel[i].terms.bias_instability);
  out += "imu_noise:\n";
  out += fmt::format("  gyro_noise_rps_rthz: {:.3e}\n", largest(c.gyro, &NoiseTerms::white));
  out += fmt::format("  gyro_bias_walk_rps2_rthz: {:.3e}\n", largest(c.gyro, &NoiseTerms::random_walk));
  out += fmt::format("  accel_noise_mps2_rthz: {:.3e}\n", largest(c.accel, &NoiseTerms::white));
  out += fmt::format("  accel_bias_walk_mps3_rthz: {:.3e}\n", largest(c.accel, &NoiseTerms::random_walk));
  return out;
}

namespace {

// One panel of the plot: log10 τ across, log10 σ up.
struct Panel {
  double x0, y0, width, height;
  double log_tau_min, log_tau_max, log_dev_min, log_dev_max;
  double x(double tau) const { return x0 + width * (std::log10(tau) - log_tau_min) / (log_tau_max - log_tau_min); }
  double y(double dev) const {
    return y0 + height * (1.0 - (std::log10(dev) - log_dev_min) / (log_dev_max - log_dev_min));
  }
};

void draw_panel(std::ofstream& svg, const std::array<AxisCalibration, 3>& axes, const Panel& p, const char* title,
                const char* unit) {
  constexpr const char* kColours[3] = {"#d62728", "#2ca02c", "#1f77b4"};
  svg << fmt::format("<rect x='{}' y='{}' width='{}' height='{}' fill='none' stroke='#444'/>\n", p.x0, p.y0, p.width,
                     p.height);
  svg << fmt::format("<text x='{}' y='{}' font-size='14' text-anchor='middle'>{}</text>\n", p.x0 + p.width / 2,
                     p.y0 - 8, title);
  for (int e = static_cast<int>(std::ceil(p.log_tau_min)); e <= static_cast<int>(std::floor(p.log_tau_max)); ++e) {
    const double x = p.x(std::pow(10.0, e));
    svg << fmt::format("<line x1='{:.1f}' y1='{}' x2='{:.1f}' y2='{}' stroke='#ddd'/>\n", x, p.y0, x, p.y0 + p.height);
    svg << fmt::format("<text x='{:.1f}' y='{}' font-size='11' text-anchor='middle'>1e{}</text>\n", x,
                       p.y0 + p.height + 14, e);
  }
  for (int e = static_cast<int>(std::ceil(p.log_dev_min)); e <= static_cast<int>(std::floor(p.log_dev_max)); ++e) {
    const double y = p.y(std::pow(10.0, e));
    svg << fmt::format("<line x1='{}' y1='{:.1f}' x2='{}' y2='{:.1f}' stroke='#ddd'/>\n", p.x0, y, p.x0 + p.width, y);
    svg << fmt::format("<text x='{}' y='{:.1f}' font-size='11' text-anchor='end'>1e{}</text>\n", p.x0 - 4, y + 4, e);
  }
  svg << fmt::format("<text x='{}' y='{}' font-size='12' text-anchor='middle'>τ (s)</text>\n", p.x0 + p.width / 2,
                     p.y0 + p.height + 30);
  svg << fmt::format(
      "<text x='{}' y='{}' font-size='12' transform='rotate(-90 {} {})' text-anchor='middle'>σ(τ) "
      "({})</text>\n",
      p.x0 - 46, p.y0 + p.height / 2, p.x0 - 46, p.y0 + p.height / 2, unit);
  for (int i = 0; i < 3; ++i) {
    std::string measured, model;
    for (const AllanPoint& a : axes[i].curve) {
      measured += fmt::format("{:.1f},{:.1f} ", p.x(a.tau_s), p.y(a.deviation));
      model += fmt::format("{:.1f},{:.1f} ", p.x(a.tau_s), p.y(axes[i].terms.deviation(a.tau_s)));
    }
    svg << fmt::format("<polyline points='{}' fill='none' stroke='{}' stroke-width='1.5'/>\n", measured, kColours[i]);
    svg << fmt::format("<polyline points='{}' fill='none' stroke='{}' stroke-dasharray='5,4'/>\n", model, kColours[i]);
    svg << fmt::format("<text x='{}' y='{}' font-size='12' fill='{}'>{}: N {:.2e}, K {:.2e}</text>\n", p.x0 + 8,
                       p.y0 + 16 + 15 * i, kColours[i], kAxes[i], axes[i].terms.white, axes[i].terms.random_walk);
  }
  svg << fmt::format(
      "<text x='{}' y='{}' font-size='11' fill='#444'>solid: measured; dashed: fit N²/τ + (2 ln2/π) B² "
      "+ K² τ/3 (slopes −½, 0, +½)</text>\n",
      p.x0 + 8, p.y0 + p.height - 8);
}

Panel panel_for(const std::array<AxisCalibration, 3>& axes, double x0, double y0) {
  double tau_min = 1e300, tau_max = 0, dev_min = 1e300, dev_max = 0;
  for (const auto& a : axes)
    for (const AllanPoint& p : a.curve) {
      tau_min = std::min(tau_min, p.tau_s);
      tau_max = std::max(tau_max, p.tau_s);
      dev_min = std::min(dev_min, std::min(p.deviation, a.terms.deviation(p.tau_s)));
      dev_max = std::max(dev_max, std::max(p.deviation, a.terms.deviation(p.tau_s)));
    }
  return {x0,
          y0,
          520,
          380,
          std::floor(std::log10(tau_min)),
          std::ceil(std::log10(tau_max)),
          std::floor(std::log10(dev_min)),
          std::ceil(std::log10(dev_max))};
}

}  // namespace

void write_allan_svg(const ImuCalibration& c, const std::filesystem::path& file) {
  std::ofstream svg(file);
  if (!svg) throw std::runtime_error(file.string() + ": cannot write");
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='1240' height='480' font-family='sans-serif'>\n"
         "<rect width='100%' height='100%' fill='white'/>\n";
  draw_panel(svg, c.gyro, panel_for(c.gyro, 70, 40), "gyro: Allan deviation", "rad/s");
  draw_panel(svg, c.accel, panel_for(c.accel, 690, 40), "accelerometer: Allan deviation", "m/s²");
  svg << "</svg>\n";
  if (!svg) throw std::runtime_error(file.string() + ": write failed");
}

}  // namespace sf::calibrate
