#pragma once
/// @file files.hpp
/// Small file helpers of the campaign folder: atomic writes that check every step, and reads.

#include <nlohmann/json.hpp>
#include <string>

namespace sim::campaign {

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so that a
/// reader sees the old file or the whole new one. Throws std::runtime_error naming the file.
void write_atomic(const std::string& path, const std::string& text);

/// The whole file; throws std::runtime_error naming it if it cannot be read.
std::string read_text(const std::string& path);

/// The last non-empty line of a text file (empty if it cannot be read): a log's last word.
std::string last_line(const std::string& path);

/// Parses a JSON file; throws std::runtime_error naming the file.
nlohmann::json read_json(const std::string& path);

}  // namespace sim::campaign
