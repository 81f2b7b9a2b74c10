#include "text_decoder.hpp"

namespace sf {

namespace {

constexpr std::uint32_t kReplacement = 0xFFFD;

bool is_high_surrogate(std::uint32_t u) { return u >= 0xD800 && u <= 0xDBFF; }
bool is_low_surrogate(std::uint32_t u) { return u >= 0xDC00 && u <= 0xDFFF; }

}  // namespace

std::string_view to_string(TextEncoding encoding) {
  switch (encoding) {
    case TextEncoding::undecided: return "undecided";
    case TextEncoding::bytes: return "ASCII/UTF-8";
    case TextEncoding::utf8_bom: return "UTF-8";
    case TextEncoding::utf16le: return "UTF-16LE";
    case TextEncoding::utf16be: return "UTF-16BE";
  }
  return "?";
}

void TextDecoder::decode(std::span<const std::uint8_t> bytes, std::string& out) {
  if (encoding_ == TextEncoding::undecided) {
    head_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    decide();
    if (encoding_ == TextEncoding::undecided) return;
    std::string held;
    held.swap(head_);
    partial_ += held;
    if (encoding_ == TextEncoding::bytes || encoding_ == TextEncoding::utf8_bom) {
      out += partial_;
      partial_.clear();
    } else {
      decode_utf16(out);
    }
    return;
  }
  if (encoding_ == TextEncoding::bytes || encoding_ == TextEncoding::utf8_bom) {
    out.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    return;
  }
  partial_.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  decode_utf16(out);
}

void TextDecoder::flush(std::string& out) {
  if (encoding_ != TextEncoding::undecided) return;
  encoding_ = TextEncoding::bytes;
  out += head_;
  head_.clear();
}

void TextDecoder::decide() {
  const auto b = [&](std::size_t i) { return static_cast<std::uint8_t>(head_[i]); };
  const std::size_t n = head_.size();
  if (n >= 3 && b(0) == 0xEF && b(1) == 0xBB && b(2) == 0xBF) {
    encoding_ = TextEncoding::utf8_bom;
    bom_ = true;
    head_.erase(0, 3);
    return;
  }
  if (n < 2) return;
  if (b(0) == 0xFF && b(1) == 0xFE) {
    encoding_ = TextEncoding::utf16le;
  } else if (b(0) == 0xFE && b(1) == 0xFF) {
    encoding_ = TextEncoding::utf16be;
  }
  if (encoding_ != TextEncoding::undecided) {
    bom_ = true;
    head_.erase(0, 2);
    return;
  }
  // UTF-16 text without a mark: its first two characters, printable ASCII in any
  // YSI file, have a zero byte each, on the same side. Two such units are asked for,
  // so that a serial line's noise (a break reads as 0x00) is not taken for UTF-16.
  const auto printable = [](std::uint8_t c) { return c >= 0x20 && c < 0x7F; };
  const bool le_start = printable(b(0)) && b(1) == 0;
  const bool be_start = b(0) == 0 && printable(b(1));
  if (le_start || be_start) {
    if (n < 4) return;
    if (le_start && printable(b(2)) && b(3) == 0) {
      encoding_ = TextEncoding::utf16le;
      return;
    }
    if (be_start && b(2) == 0 && printable(b(3))) {
      encoding_ = TextEncoding::utf16be;
      return;
    }
  }
  if (b(0) != 0xEF || b(1) != 0xBB || n >= 3) encoding_ = TextEncoding::bytes;  // EF BB: maybe a mark
}

void TextDecoder::decode_utf16(std::string& out) {
  const bool little = encoding_ == TextEncoding::utf16le;
  std::size_t i = 0;
  for (; i + 1 < partial_.size(); i += 2) {
    const auto lo = static_cast<std::uint8_t>(partial_[little ? i : i + 1]);
    const auto hi = static_cast<std::uint8_t>(partial_[little ? i + 1 : i]);
    const std::uint32_t unit = (static_cast<std::uint32_t>(hi) << 8) | lo;
    if (high_surrogate_ != 0) {
      const std::uint32_t high = high_surrogate_;
      high_surrogate_ = 0;
      if (is_low_surrogate(unit)) {
        append_code_point(0x10000 + ((high - 0xD800) << 10) + (unit - 0xDC00), out);
        continue;
      }
      ++invalid_units_;
      append_code_point(kReplacement, out);
    }
    if (is_high_surrogate(unit)) {
      high_surrogate_ = unit;
    } else if (is_low_surrogate(unit)) {
      ++invalid_units_;
      append_code_point(kReplacement, out);
    } else {
      append_code_point(unit, out);
    }
  }
  partial_.erase(0, i);
}

void TextDecoder::append_code_point(std::uint32_t cp, std::string& out) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

}  // namespace sf
