#pragma once
/// @file json_file.hpp
/// A JSON document read from a file the way an input that may be hostile should be: at
/// most kMaxJsonBytes, nested at most kMaxJsonDepth deep, no key twice in one object, and
/// every error naming the file (preset files, machine files).

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace washout::io {

inline constexpr std::size_t kMaxJsonBytes = 1 << 20;  ///< 1 MiB: a machine or preset is a few kB
inline constexpr int kMaxJsonDepth = 32;               ///< objects and arrays within each other

/// A JSON file refused; what() is "PATH: why".
class JsonFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads and parses `path` under the limits above.  Throws JsonFileError naming the file:
/// unreadable, too large, not JSON (with nlohmann's byte position; a number out of
/// double's range is not JSON here), too deep, or a key repeated in an object.
[[nodiscard]] nlohmann::json read_json_file(const std::string& path);

}  // namespace washout::io
