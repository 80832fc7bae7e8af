#include "core/io/xml_text.h"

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
  std::string text = TextTable::Num(v);
  if (text.find_first_of("eE") == std::string::npos) return text;
  // at most 15 decimals: libxml2 refuses xs:decimal text of more than 24 digits
  char buf[400];
  std::snprintf(buf, sizeof buf, "%.15f", v);
  text = buf;
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text == "-0" ? "0" : text;
}

}  // namespace gdch
