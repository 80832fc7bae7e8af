// JSON form of a tree summary (`gdch tree --json`).
#pragma once

#include <string>

#include "core/tree/tree_summary.h"

namespace gdch {

/// The summary as a JSON document (schema in docs/tree-format.md, "summary").
std::string TreeSummaryToJson(const TreeSummary& summary);

}  // namespace gdch
