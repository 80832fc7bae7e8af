#include "core/data/text_table.h"

#include <charconv>
#include <stdexcept>

namespace gdch {

TextTable::TextTable(const std::vector<std::string>& header) : columns_(header.size()) {
  Row(header);
}

void TextTable::Row(const std::vector<std::string>& fields) {
  if (fields.size() != columns_)
    throw std::logic_error("TextTable: row width differs from the header's");
  for (size_t c = 0; c < fields.size(); ++c) out_ << (c ? "," : "") << fields[c];
  out_ << '\n';
}

std::string TextTable::Quoted(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string TextTable::Num(double value) {
  if (value == 0.0) return "0";  // also folds -0
  char buf[64];
  const auto result = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, result.ptr);
}

}  // namespace gdch
