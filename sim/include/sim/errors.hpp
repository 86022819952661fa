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

}  // namespace sim
