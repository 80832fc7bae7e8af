// PrintableText: what a message may show of a file that is not text.
#include <doctest/doctest.h>

#include <random>
#include <string>

#include "core/base/printable_text.h"

namespace gdch {
namespace {

TEST_CASE("printable text: control bytes and broken UTF-8 escaped, valid UTF-8 kept") {
  CHECK(PrintableText("plain, text: 1.5 m/s") == "plain, text: 1.5 m/s");
  CHECK(PrintableText("two\nlines\tand a tab") == "two\nlines\tand a tab");
  // an escape sequence that would clear the terminal, a NUL, DEL
  CHECK(PrintableText(std::string("\x1b[2J\0x\x7f", 7)) == "\\x1b[2J\\x00x\\x7f");
  // valid two-, three- and four-byte sequences: "°", "€", an emoji
  CHECK(PrintableText("90\xC2\xB0 \xE2\x82\xAC \xF0\x9F\x9A\x97") ==
        "90\xC2\xB0 \xE2\x82\xAC \xF0\x9F\x9A\x97");
  // a lone continuation byte, a truncated sequence, an overlong form, a surrogate
  CHECK(PrintableText("\x80") == "\\x80");
  CHECK(PrintableText("\xE2\x82") == "\\xe2\\x82");
  CHECK(PrintableText("\xC0\xAF") == "\\xc0\\xaf");
  CHECK(PrintableText("\xED\xA0\x80") == "\\xed\\xa0\\x80");
  CHECK(PrintableText("\xff\xfe") == "\\xff\\xfe");
}

TEST_CASE("printable text: on random bytes, every output byte is printable or valid UTF-8") {
  std::mt19937 rng(17);
  for (int round = 0; round < 500; ++round) {
    std::string bytes(1 + rng() % 64, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() % 256);
    const std::string out = PrintableText(bytes);
    // printable is a fixed point: escaping twice changes nothing more
    CHECK(PrintableText(out) == out);
    for (unsigned char c : out) CHECK((c >= 0x20 || c == '\n' || c == '\t'));
    for (unsigned char c : out) CHECK(c != 0x7f);
  }
}

}  // namespace
}  // namespace gdch
