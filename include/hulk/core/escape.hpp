#pragma once
/// @file
/// Bytes of user text made safe to put into an error message: printable ASCII and
/// well-formed UTF-8 characters stay as they are, every other byte (controls, NUL, DEL,
/// stray or overlong UTF-8 bytes, encoded surrogates) is written `\xNN`, and a backslash is
/// doubled, so that a message is one line that cannot be cut short or mistaken for terminal
/// control. Every reader and tool of hulk (formulas, words, MPS files, scenario files)
/// quotes user text in its errors through `escape_text`.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace hulk {

/// Length of the well-formed UTF-8 character (RFC 3629, Sec. 4) at `text[pos]` that is not
/// a control character, or 0.
[[nodiscard]] inline std::size_t printable_utf8_length(std::string_view text,
                                                       std::size_t pos) noexcept {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[pos + k]); };
  const unsigned char b0 = byte(0);
  if (b0 >= 0x20 && b0 < 0x7F) return 1;
  std::size_t length = 0;
  std::uint32_t code = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
    code = b0 & 0x1Fu;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    code = b0 & 0x0Fu;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    code = b0 & 0x07u;
  } else {
    return 0;
  }
  if (pos + length > text.size()) return 0;
  for (std::size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xC0u) != 0x80u) return 0;
    code = (code << 6) | (byte(k) & 0x3Fu);
  }
  const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
  const bool surrogate = code >= 0xD800 && code <= 0xDFFF;
  if (overlong || surrogate || code > 0x10FFFF || code < 0xA0) return 0;  // < 0xA0: C1
  return length;
}

/// `text` with every byte that is not printable written `\xNN` (see the file comment).
/// With `double_backslash = false` a backslash stays single, so the function can be applied
/// again to a message that already holds escapes (`one_line` below) without changing them.
[[nodiscard]] inline std::string escape_text(std::string_view text, bool double_backslash = true) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (std::size_t pos = 0; pos < text.size();) {
    if (text[pos] == '\\' && double_backslash) {
      out += "\\\\";
      ++pos;
      continue;
    }
    const std::size_t length = printable_utf8_length(text, pos);
    if (length != 0) {
      out.append(text.substr(pos, length));
      pos += length;
      continue;
    }
    const auto b = static_cast<unsigned char>(text[pos]);
    out += "\\x";
    out += hex[b >> 4];
    out += hex[b & 0xFu];
    ++pos;
  }
  return out;
}

/// The character at `text[pos]` for a message: a whole printable UTF-8 character, or one
/// byte escaped as `\xNN`.
/// A whole message made one printable line: as `escape_text`, backslashes kept.
[[nodiscard]] inline std::string one_line(std::string_view message) { return escape_text(message, false); }

[[nodiscard]] inline std::string escape_character_at(std::string_view text, std::size_t pos) {
  const std::size_t length = printable_utf8_length(text, pos);
  return escape_text(text.substr(pos, length == 0 ? 1 : length));
}

}  // namespace hulk
