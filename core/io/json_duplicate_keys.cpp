#include "core/io/json_duplicate_keys.h"

#include <map>
#include <vector>

#include "core/base/input_error.h"
#include "core/io/json_reader.h"

namespace gdch::io {

namespace {

struct Position {
  size_t line = 1, column = 1;
  std::string Text() const {
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
  }
};

// one open object or array: its pointer, and for an object the keys seen with their places
struct Container {
  bool object = false;
  std::string pointer;
  size_t index = 0;                       // array: the element being read
  std::string key;                        // object: the member being read
  std::map<std::string, Position> keys;  // object: every key so far
};

// a scanner over valid JSON that knows, at each string, whether it is a key
class DuplicateKeyScanner {
 public:
  explicit DuplicateKeyScanner(const std::string& text) : text_(text) {}

  void Run() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '"') {
        String();
        continue;
      }
      if (c == '{' || c == '[') Open(c == '{');
      if ((c == '}' || c == ']') && !stack_.empty()) stack_.pop_back();
      if (c == ',' && !stack_.empty() && !stack_.back().object) ++stack_.back().index;
      Advance();
    }
  }

 private:
  // the pointer of the value about to be read inside the innermost container
  std::string ChildPointer() const {
    if (stack_.empty()) return "";
    const Container& c = stack_.back();
    return c.object ? JoinPointer(c.pointer, c.key) : JoinPointer(c.pointer, c.index);
  }

  void Open(bool object) {
    Container c;
    c.object = object;
    c.pointer = ChildPointer();
    stack_.push_back(std::move(c));
  }

  // a string: a key when it is followed by ':'
  void String() {
    const Position start = here_;
    const size_t begin = at_;
    Advance();  // the opening quote
    while (at_ < text_.size() && text_[at_] != '"') {
      if (text_[at_] == '\\' && at_ + 1 < text_.size()) Advance();
      Advance();
    }
    if (at_ >= text_.size()) return;  // (never in text the parser accepted; nothing to check)
    Advance();  // the closing quote
    size_t next = at_;
    while (next < text_.size() && (text_[next] == ' ' || text_[next] == '\t' ||
                                   text_[next] == '\n' || text_[next] == '\r'))
      ++next;
    if (next >= text_.size() || text_[next] != ':' || stack_.empty() || !stack_.back().object)
      return;
    Container& object = stack_.back();
    const std::string key = text_.substr(begin + 1, at_ - begin - 2);
    const auto [it, added] = object.keys.emplace(key, start);
    if (!added)
      throw InputError(start.Text(), "key \"" + key + "\" appears twice in " +
                                         (object.pointer.empty() ? "the root object"
                                                                 : object.pointer) +
                                         " (first at " + it->second.Text() + ")");
    object.key = key;
  }

  void Advance() {
    if (text_[at_] == '\n') {
      ++here_.line;
      here_.column = 1;
    } else {
      ++here_.column;  // (in bytes, as the parser's own messages count them)
    }
    ++at_;
  }

  const std::string& text_;
  size_t at_ = 0;
  Position here_;
  std::vector<Container> stack_;
};

}  // namespace

void RejectDuplicateKeys(const std::string& text) { DuplicateKeyScanner(text).Run(); }

}  // namespace gdch::io
