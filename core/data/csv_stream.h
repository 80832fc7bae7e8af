// A streaming reader of delimited text files with a header line: one row in memory at a
// time, columns looked up by name, every error naming the file, line and column.
#pragma once

#include <cstdint>
#include <istream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace gdch {

/// Reads rows of a comma-separated file (or, when the header holds no comma, a file
/// separated by runs of spaces and tabs, as NGSIM's original text release is). Fields are
/// not quoted in any of the datasets gdch reads; a double quote in a field is refused rather
/// than guessed at. Blank lines are skipped; "\r\n" line ends are accepted.
class CsvStream {
 public:
  /// Reads the header from `in`. `source` names the input in messages (a file path).
  /// Throws InputError for an empty input or a header with empty or repeated names.
  CsvStream(std::istream& in, std::string source);
  /// Opens and reads the header of a file; throws InputError when it cannot be opened.
  static std::unique_ptr<CsvStream> Open(const std::string& path);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& header() const { return header_; }
  /// Index of a column, or -1.
  int Find(std::string_view name) const;
  /// Index of a column that must exist; throws InputError naming the file and listing the
  /// header when it does not.
  int Require(std::string_view name) const;

  /// Advances to the next non-blank row; false at the end of the input. Throws InputError
  /// when the row's field count differs from the header's.
  bool Next();
  /// 1-based line number of the current row.
  int64_t line() const { return line_; }
  /// Data rows read so far (the header not counted).
  int64_t rows() const { return rows_; }
  /// The raw text of field `column` of the current row.
  std::string_view Text(int column) const { return fields_[static_cast<size_t>(column)]; }
  /// Field `column` as a finite number; throws InputError "FILE: line L, column C (NAME):
  /// expected a number, found 'X'".
  double Number(int column) const;
  /// Field `column` as an integer (a number with no fractional part within 2^53).
  int64_t Integer(int column) const;
  /// An InputError located at the current row and column, with `message`.
  [[noreturn]] void Fail(int column, const std::string& message) const;
  /// An InputError located at the current row.
  [[noreturn]] void FailRow(const std::string& message) const;

 private:
  bool ReadLine();
  void Split();

  std::istream& in_;
  std::unique_ptr<std::istream> owned_;
  std::string source_;
  std::vector<std::string> header_;
  std::string text_;
  std::vector<std::string_view> fields_;
  int64_t line_ = 0;
  int64_t rows_ = 0;
  bool whitespace_ = false;
};

}  // namespace gdch
