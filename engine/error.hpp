#pragma once
// User-facing errors: bad input, missing files, a run that cannot go on. The message is complete
// (it names the file, line and key where there is one) and is printed as it is.

#include <stdexcept>
#include <string>
#include <string_view>

namespace moonpool {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// text fit for a terminal: control bytes and bytes that are not UTF-8 as \xNN (a garbage file's
// bytes quoted in a message cannot garble the terminal), cut to about max_bytes
inline std::string printable(std::string_view s, std::size_t max_bytes = 4096) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (out.size() >= max_bytes) {
      out += "... (" + std::to_string(s.size() - i) + " more bytes)";
      break;
    }
    const auto c = static_cast<unsigned char>(s[i]);
    // length of a well-formed UTF-8 sequence starting here (0: not one)
    std::size_t n = c < 0x80 ? 1 : (c & 0xe0) == 0xc0 && c >= 0xc2 ? 2 : (c & 0xf0) == 0xe0 ? 3 : (c & 0xf8) == 0xf0 && c <= 0xf4 ? 4 : 0;
    for (std::size_t k = 1; k < n; ++k)
      if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) & 0xc0) != 0x80) n = 0;
    if (n == 1 && (c >= 0x20 || c == '\n' || c == '\t') && c != 0x7f) {
      out += static_cast<char>(c);
    } else if (n > 1) {
      out.append(s.substr(i, n));
    } else {
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 0xf];
      n = 1;
    }
    i += n;
  }
  return out;
}

}  // namespace moonpool
