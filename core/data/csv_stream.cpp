#include "core/data/csv_stream.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/base/input_error.h"

namespace gdch {

namespace {

// the longest line accepted: far beyond any dataset row, short enough that a binary file
// without newlines cannot make the reader hold gigabytes
constexpr size_t kMaxLineBytes = 1 << 20;

std::string Quote(std::string_view text) {
  std::string shown(text.substr(0, 40));
  if (text.size() > 40) shown += "...";
  return "'" + shown + "'";
}

}  // namespace

CsvStream::CsvStream(std::istream& in, std::string source) : in_(in), source_(std::move(source)) {
  // header: the first non-blank line
  if (!ReadLine()) throw InputError(source_, "empty file, expected a header line");
  whitespace_ = text_.find(',') == std::string::npos;
  Split();
  for (size_t c = 0; c < fields_.size(); ++c) {
    std::string name(fields_[c]);
    if (name.empty()) Fail(static_cast<int>(c), "empty column name in the header");
    for (const std::string& earlier : header_)
      if (earlier == name)
        Fail(static_cast<int>(c), "column '" + name + "' appears twice in the header");
    header_.push_back(std::move(name));
  }
  // strip a UTF-8 byte-order mark from the first name
  if (!header_.empty() && header_[0].rfind("\xEF\xBB\xBF", 0) == 0) header_[0].erase(0, 3);
}

std::unique_ptr<CsvStream> CsvStream::Open(const std::string& path) {
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) throw InputError(path, "cannot open file");
  auto stream = std::unique_ptr<CsvStream>(new CsvStream(*file, path));
  stream->owned_ = std::move(file);
  return stream;
}

int CsvStream::Find(std::string_view name) const {
  for (size_t c = 0; c < header_.size(); ++c)
    if (header_[c] == name) return static_cast<int>(c);
  return -1;
}

int CsvStream::Require(std::string_view name) const {
  const int c = Find(name);
  if (c >= 0) return c;
  // (the header of a file that is not a table can be a megabyte: the first names only)
  std::string have;
  for (const std::string& h : header_) {
    if (have.size() > 200) {
      have += ", ...";
      break;
    }
    have += (have.empty() ? "" : ", ") + (h.size() > 40 ? h.substr(0, 40) + "..." : h);
  }
  throw InputError(source_ + ": line 1",
                   "missing column '" + std::string(name) + "' (the header has: " + have + ")");
}

bool CsvStream::ReadLine() {
  while (true) {
    text_.clear();
    // read one line, refusing overlong ones before they are held whole
    int ch;
    bool any = false;
    while ((ch = in_.get()) != EOF) {
      any = true;
      if (ch == '\n') break;
      if (text_.size() >= kMaxLineBytes)
        throw InputError(
            source_ + ": line " + std::to_string(line_ + 1),
            "line longer than " + std::to_string(kMaxLineBytes) + " bytes (not a text table?)");
      text_.push_back(static_cast<char>(ch));
    }
    if (!any) return false;
    ++line_;
    if (!text_.empty() && text_.back() == '\r') text_.pop_back();
    if (text_.find_first_not_of(" \t") != std::string::npos) return true;
    if (ch == EOF) return false;
  }
}

void CsvStream::Split() {
  fields_.clear();
  const std::string_view text(text_);
  if (whitespace_) {
    size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
      if (i >= text.size()) break;
      size_t j = i;
      while (j < text.size() && text[j] != ' ' && text[j] != '\t') ++j;
      fields_.push_back(text.substr(i, j - i));
      i = j;
    }
  } else {
    size_t i = 0;
    while (true) {
      size_t j = text.find(',', i);
      if (j == std::string_view::npos) j = text.size();
      std::string_view field = text.substr(i, j - i);
      // trim spaces around a field
      while (!field.empty() && (field.front() == ' ' || field.front() == '\t'))
        field.remove_prefix(1);
      while (!field.empty() && (field.back() == ' ' || field.back() == '\t'))
        field.remove_suffix(1);
      fields_.push_back(field);
      if (j >= text.size()) break;
      i = j + 1;
    }
  }
  for (size_t c = 0; c < fields_.size(); ++c)
    if (fields_[c].find('"') != std::string_view::npos)
      Fail(static_cast<int>(c), "quoted fields are not supported, found " + Quote(fields_[c]));
}

bool CsvStream::Next() {
  if (!ReadLine()) return false;
  ++rows_;
  Split();
  if (fields_.size() != header_.size())
    FailRow("expected " + std::to_string(header_.size()) + " fields as in the header, found " +
            std::to_string(fields_.size()));
  return true;
}

double CsvStream::Number(int column) const {
  const std::string_view text = fields_[static_cast<size_t>(column)];
  double value = 0.0;
  // from_chars for doubles is in libstdc++ 11+; it accepts no leading '+', so skip one
  std::string_view digits = text;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
    Fail(column, "expected a number, found " +
                     (text.empty() ? std::string("an empty field") : Quote(text)));
  if (!std::isfinite(value)) Fail(column, "expected a finite number, found " + Quote(text));
  return value;
}

int64_t CsvStream::Integer(int column) const {
  const double value = Number(column);
  if (value != std::floor(value) || std::fabs(value) > 9007199254740992.0)
    Fail(column, "expected an integer, found " + Quote(fields_[static_cast<size_t>(column)]));
  return static_cast<int64_t>(value);
}

void CsvStream::Fail(int column, const std::string& message) const {
  std::string where =
      source_ + ": line " + std::to_string(line_) + ", column " + std::to_string(column + 1);
  if (column >= 0 && static_cast<size_t>(column) < header_.size())
    where += " (" + header_[static_cast<size_t>(column)] + ")";
  throw InputError(where, message);
}

void CsvStream::FailRow(const std::string& message) const {
  throw InputError(source_ + ": line " + std::to_string(line_), message);
}

}  // namespace gdch
