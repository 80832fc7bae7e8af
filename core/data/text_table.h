// Building comma-separated text: a header and rows of fields, quoted only where a caller
// asks (the dataset formats have no quoting), numbers in their shortest exact form.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace gdch {

class TextTable {
 public:
  explicit TextTable(const std::vector<std::string>& header);
  /// Appends a row; its field count must equal the header's (std::logic_error otherwise).
  void Row(const std::vector<std::string>& fields);
  /// The text so far, header first, "\n" line ends.
  std::string str() const { return out_.str(); }
  /// Free text as one field: as it is, or in double quotes (quotes doubled, RFC 4180) when it
  /// holds a comma, a quote or a line end.
  static std::string Quoted(const std::string& text);
  /// The shortest decimal text that reads back as exactly `value`.
  static std::string Num(double value);

 private:
  size_t columns_;
  std::ostringstream out_;
};

}  // namespace gdch
