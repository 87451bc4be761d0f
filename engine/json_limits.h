// Limits a JSON text must keep before nlohmann parses it: nesting depth (so no later copy, dump or
// comparison of a value can recurse deeply) and numbers a double can hold. Each problem is
// reported with the file, line and column and the key path of the value.
#pragma once

#include <string>

namespace medusa {

// Arrays and objects nested deeper than this are rejected (the root is level 1).
constexpr int kMaxJsonDepth = 64;

// Throws InputError "<file>:<line>:<column>: <key path>: nested deeper than 64 levels" or
// "<file>:<line>:<column>: <key path>: number out of range: 1e400". Text that is not valid JSON
// is left for the parser to report: the scan stops where it first stops understanding it.
void check_json_limits(const std::string& text, const std::string& file);

// "<line>:<column>" (both 1-based) of the byte at `offset` of `text`.
std::string line_and_column(const std::string& text, size_t offset);

}  // namespace medusa
