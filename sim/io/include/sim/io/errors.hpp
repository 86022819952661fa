#pragma once
/// @file errors.hpp
/// Bad input at load time: one exception type whose message names the file and the field.

#include <stdexcept>
#include <string>

namespace sim {

/// Thrown for malformed or invalid input files. what() reads "FILE: FIELD: what was expected".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& expected)
      : std::runtime_error(file + ": " + (field.empty() ? "" : field + ": ") + expected),
        file_(file),
        field_(field) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  std::string file_, field_;
};

/// Thrown when an output file cannot be written (a full disk, a removed folder). what() reads
/// "FILE: what failed". A run that meets one stops at once and writes no summary.json.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& file, const std::string& what)
      : std::runtime_error(file + ": " + what), file_(file) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

}  // namespace sim
