// Building comma-separated text: a header and rows of fields with no quoting (the dataset
// formats have none), numbers in their shortest exact form.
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
  /// The shortest decimal text that reads back as exactly `value`.
  static std::string Num(double value);

 private:
  size_t columns_;
  std::ostringstream out_;
};

}  // namespace gdch
