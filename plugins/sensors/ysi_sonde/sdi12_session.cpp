#include "sdi12_session.hpp"

#include <cmath>

#include "ysi_text.hpp"

namespace sf {

namespace {

// aD0! … aD9! (SDI-12 1.3): ten data commands at most per measurement.
constexpr int kMaxDataCommand = 9;

bool is_address(char c) { return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }

bool has_letter(std::string_view s) {
  for (char c : s)
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) return true;
  return false;
}

// "+17.5+12.05-3" → 17.5, 12.05, -3: each value starts with its sign (docs/ysi-sonde.md §3).
bool parse_signed_values(std::string_view body, std::vector<double>& out) {
  while (!body.empty()) {
    const std::size_t next = body.find_first_of("+-", 1);
    const std::string_view text = body.substr(0, next);
    const auto value = ysi::parse_decimal(text);
    if (!value || (text.front() != '+' && text.front() != '-')) return false;
    out.push_back(*value);
    body = next == std::string_view::npos ? std::string_view{} : body.substr(next);
  }
  return true;
}

}  // namespace

Sdi12Session::Sdi12Session(const YsiConfig& config)
    : address_(config.address), latency_ns_(config.latency_ns), emitter_(config.lag_ns) {
  for (const auto& c : config.columns) columns_.push_back(map_column(c));
}

void Sdi12Session::write(const std::string& command, SensorContext& context) {
  context.write({reinterpret_cast<const std::uint8_t*>(command.data()), command.size()});
}

void Sdi12Session::request_measurement(SensorContext& context) {
  state_ = State::awaiting_measurement;
  values_.clear();
  announced_ = 0;
  next_data_ = 0;
  write(std::string{address_} + "M!", context);
}

void Sdi12Session::request_data(SensorContext& context) {
  write(std::string{address_} + "D" + std::to_string(next_data_) + "!", context);
}

void Sdi12Session::abandon(std::string_view reason, std::string_view detail, SensorContext& context) {
  context.parse_error(reason, detail);
  request_measurement(context);
}

void Sdi12Session::on_line(std::string_view raw, TimeNs t_receive_ns, SensorContext& context) {
  std::string_view line = ysi::trim(raw);
  // An echoed command ends with '!'; what follows it on the line is the response.
  if (const std::size_t bang = line.rfind('!'); bang != std::string_view::npos) line = ysi::trim(line.substr(bang + 1));
  if (line.empty()) return;
  if (!is_address(line.front())) return context.parse_error("not an SDI-12 response", line);
  if (line.front() != address_) return context.parse_error("SDI-12 response from another address", line);
  const std::string_view body = line.substr(1);

  if (body.empty()) {
    // The service request — or, while collecting, a D response with no values: the
    // sonde has no (more) data for this measurement.
    if (state_ == State::awaiting_service) {
      state_ = State::collecting;
      return request_data(context);
    }
    if (state_ == State::collecting) return abandon("SDI-12 data set incomplete", line, context);
    return;  // a service request for a measurement not seen (a replay starting mid-way)
  }
  if (body.size() == 4 && ysi::all_digits(body)) return on_measurement_reply(body, context);
  if (body.front() == '+' || body.front() == '-') return on_data(line, body, t_receive_ns, context);
  // Identification (`a13YSIIWQSG…`, docs/ysi-sonde.md §3) and other replies this plugin does not
  // ask for carry letters; digits-only bodies of another length are corrupt.
  if (!has_letter(body)) context.parse_error("unrecognised SDI-12 response", line);
}

void Sdi12Session::on_measurement_reply(std::string_view body, SensorContext& context) {
  if (state_ == State::collecting && !values_.empty())
    context.parse_error("SDI-12 data set incomplete", "a new measurement began");
  const int seconds = std::stoi(std::string(body.substr(0, 3)));
  values_.clear();
  next_data_ = 0;
  announced_ = body[3] - '0';
  if (announced_ == 0) {
    return abandon("SDI-12 measurement without values", std::string{address_} + std::string(body), context);
  }
  if (seconds > 0) {
    state_ = State::awaiting_service;
    return;
  }
  state_ = State::collecting;  // ready now: no service request follows
  request_data(context);
}

void Sdi12Session::on_data(std::string_view line, std::string_view body, TimeNs t_receive_ns, SensorContext& context) {
  // Data without an announced measurement (a replay starting mid-way, or the rest of
  // a set already dropped) cannot be placed: skipped.
  if (state_ == State::awaiting_measurement) return;
  // Data while the service request is awaited: the request was lost, the data is here.
  state_ = State::collecting;
  if (!parse_signed_values(body, values_)) return abandon("SDI-12 value not a number", line, context);
  if (static_cast<int>(values_.size()) > announced_) return abandon("SDI-12 more values than announced", line, context);
  if (static_cast<int>(values_.size()) == announced_) return on_complete(t_receive_ns, context);
  if (++next_data_ > kMaxDataCommand) return abandon("SDI-12 data set incomplete", line, context);
  request_data(context);
}

void Sdi12Session::on_complete(TimeNs t_receive_ns, SensorContext& context) {
  if (values_.size() != columns_.size()) {
    if (!warned_count_) {
      context.log().warn("the sonde sends " + std::to_string(values_.size()) + " SDI-12 values but `columns` lists " +
                         std::to_string(columns_.size()) + ": set `columns` to the sonde's SDI-12 output order");
      warned_count_ = true;
    }
    return abandon("SDI-12 value count differs from columns", std::to_string(values_.size()) + " values", context);
  }
  std::vector<WaterQualityParameter> parameters;
  for (std::size_t i = 0; i < values_.size(); ++i) {
    const ColumnMapping& c = columns_[i];
    const double normalised = values_[i] * c.scale + c.offset;
    // A 300-digit "value" times a unit scale is infinite (found with the fuzz target's
    // checks): the set holds no reading.
    if (!std::isfinite(normalised))
      return abandon("SDI-12 value out of range", std::to_string(i) + ": " + c.name, context);
    parameters.push_back({c.name, c.unit, normalised});
  }
  SensorContextSink sink(context);
  emitter_.emit(parameters, t_receive_ns - latency_ns_, t_receive_ns, sink);
  request_measurement(context);
}

}  // namespace sf
