#include "core/io/xml_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/data/text_table.h"

namespace gdch {

std::string XmlEscaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string XmlNumber(double v) { return TextTable::Num(v); }

std::string XmlDecimal(double v) {
  if (std::abs(v) < 1e-12) return "0";
  std::string text = TextTable::Num(v);
  if (text.find_first_of("eE") == std::string::npos) return text;
  // enough fixed digits for 17 significant ones, then the trailing zeros trimmed
  const int digits = std::max(1, 17 - static_cast<int>(std::floor(std::log10(std::abs(v)))));
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  text = buf;
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

}  // namespace gdch
