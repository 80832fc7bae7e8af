// Internal to core/io: JSON objects may not repeat a key. nlohmann-json keeps the last of
// repeated keys without a word, so a scenario edited by hand could silently lose a value.
#pragma once

#include <string>

namespace gdch::io {

/// Throws InputError at the second occurrence ("line L, column C") naming the key, the
/// object's JSON pointer and where the first occurrence is. `text` must be valid JSON
/// (checked by the parser first); keys are compared as written, escapes included.
void RejectDuplicateKeys(const std::string& text);

}  // namespace gdch::io
