// Text safe to print to a terminal: messages may quote bytes of a file that is not text.
#pragma once

#include <string>
#include <string_view>

namespace gdch {

/// `text` with every byte that is not printable shown as \xNN: control characters (except
/// newline and tab), DEL, and bytes that are not part of a valid UTF-8 sequence. Valid
/// UTF-8 (names with accents, degree signs) is kept as it is.
std::string PrintableText(std::string_view text);

}  // namespace gdch
