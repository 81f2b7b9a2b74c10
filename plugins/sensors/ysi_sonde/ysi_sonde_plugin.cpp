#include "ysi_sonde_plugin.hpp"

namespace sf {

namespace {

// Enough of an overlong line to recognise it in the log.
constexpr std::size_t kDetailChars = 80;

}  // namespace

YsiSondePlugin::YsiSondePlugin(const SensorSetup& setup) : YsiSondePlugin(ysi_config_from_yaml(setup.params)) {}

YsiSondePlugin::YsiSondePlugin(const YsiConfig& config) {
  if (config.format == YsiFormat::sdi12) {
    sdi12_.emplace(config);
  } else {
    six_series_.emplace(config);
  }
}

void YsiSondePlugin::start(SensorContext& context) {
  if (sdi12_) sdi12_->start(context);
}

void YsiSondePlugin::on_bytes(std::span<const std::uint8_t> bytes, TimeNs t_receive_ns, SensorContext& context) {
  last_receive_ns_ = t_receive_ns;
  text_.clear();
  decoder_.decode(bytes, text_);
  if (!encoding_logged_ && decoder_.encoding() != TextEncoding::undecided) {
    encoding_logged_ = true;
    if (decoder_.encoding() != TextEncoding::bytes)
      context.log().info("text read as " + std::string(to_string(decoder_.encoding())) +
                         (decoder_.had_byte_order_mark() ? " (byte-order mark)" : ""));
  }
  on_text(text_, t_receive_ns, context);
}

void YsiSondePlugin::on_text(std::string_view text, TimeNs t_receive_ns, SensorContext& context) {
  const auto* begin = reinterpret_cast<const std::uint8_t*>(text.data());
  framer_.feed(
      std::span<const std::uint8_t>(begin, text.size()),
      [&](std::string_view line) {
        if (sdi12_) {
          sdi12_->on_line(line, t_receive_ns, context);
        } else {
          SensorContextSink sink(context);
          six_series_->on_line(line, t_receive_ns, sink);
        }
      },
      [&](std::string_view start) {
        if (six_series_) {
          SensorContextSink sink(context);
          six_series_->on_overlong_line(start.substr(0, kDetailChars), sink);
        } else {
          context.parse_error("line too long", start.substr(0, kDetailChars));
        }
      });
}

void YsiSondePlugin::on_reconnect(SensorContext& context) {
  // A new stream: its encoding is decided afresh (a sonde back after a file, or the
  // other way round).
  decoder_.reset();
  encoding_logged_ = false;
  framer_.reset();
  if (sdi12_) {
    sdi12_->reset(context);
  } else {
    six_series_->reset();
  }
}

}  // namespace sf

namespace sf {

void YsiSondePlugin::stop(SensorContext& context) {
  // The last line of a file need not end with a line break.
  text_.clear();
  decoder_.flush(text_);
  text_ += '\n';
  if (!sdi12_) on_text(text_, last_receive_ns_, context);
  if (!six_series_) return;
  const YsiLineTally& tally = six_series_->tally();
  if (tally.lines() == 0) return;
  context.log().info(summary(tally));
  if (const auto hint = no_sample_hint(tally, decoder_.encoding())) context.log().warn(*hint);
}

}  // namespace sf
