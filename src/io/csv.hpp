#pragma once
/// @file csv.hpp
/// CSV in and out for trajectories and replays: columns found by name, '#' lines and
/// blank lines skipped, every error naming file, line and column; output written to a
/// temporary file and renamed into place, so no partial file is ever left behind.

#include <charconv>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace washout::io {

/// An input error at a place in a file.  what() is "FILE:LINE:COLUMN: message"
/// (COLUMN 0 when the error concerns a whole line).
class CsvError : public std::runtime_error {
 public:
  CsvError(const std::string& file, std::size_t line, std::size_t column,
           const std::string& message);
  [[nodiscard]] std::size_t line() const { return line_; }
  [[nodiscard]] std::size_t column() const { return column_; }

 private:
  std::size_t line_, column_;
};

/// The cells of one CSV line, split at commas, each trimmed of spaces (JSBSim pads its
/// socket output's numbers to a fixed width).  Views into `line`.
void split_cells(std::string_view line, std::vector<std::string_view>& cells);

/// `cell` as a number ('+' allowed, nothing else around it); false if it is not one.
/// `finite` is false for an out-of-range value, NaN or ±Inf.
[[nodiscard]] bool parse_number(std::string_view cell, double& value, bool& finite);

/// The resolution a number was printed with: one unit in its last digit (0.0083333
/// → 1e-7, 100.0083 → 1e-4, 1.5e-05 → 1e-6; an integer → 1).
[[nodiscard]] double printed_resolution(std::string_view cell);

/// Reads a CSV file row by row (streamed: one line in memory at a time).
class CsvReader {
 public:
  /// Opens the file and reads its header (a first cell `<LABELS>`, as JSBSim's socket
  /// output writes it, is not a column: a recorded stream reads as its CSV).  Throws CsvError if it
  /// cannot be opened, is empty, or has no header.
  explicit CsvReader(std::string path);
  /// A file without a header row (a recorded stream of a fixed field order): its columns
  /// are `names`.
  CsvReader(std::string path, std::vector<std::string> names);

  /// Index of the named column; throws CsvError (at the header line) if absent.
  [[nodiscard]] std::size_t column(std::string_view name) const;
  [[nodiscard]] std::optional<std::size_t> find_column(std::string_view name) const;

  /// Advances to the next data row; false at the end of the file.  Throws CsvError if
  /// the row has fewer cells than the header.
  bool next();

  /// The cell at `column` of the current row as a finite number; throws CsvError
  /// naming file, line and column if it is not a number or not finite.
  [[nodiscard]] double number(std::size_t column) const;
  /// The text of the cell at `column` of the current row, trimmed.
  [[nodiscard]] std::string_view cell(std::size_t column) const { return cells_.at(column); }

  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] std::size_t line() const { return line_no_; }

 private:
  bool read_line();
  void split();

  std::string path_;
  std::ifstream in_;
  std::string line_;
  std::vector<std::string> names_;
  std::vector<std::string_view> cells_;
  std::size_t line_no_ = 0, header_line_ = 0;
};

/// Shortest decimal text that reads back as the same double.
[[nodiscard]] std::string format_double(double v);

/// An output file that appears under its name only when `commit()` is called: data go
/// to PATH.tmp.PID, renamed over PATH at commit; if the object dies uncommitted (an
/// error, an exception) the temporary file is removed and PATH is untouched.  The first
/// AtomicFile installs handlers for SIGINT, SIGTERM and SIGHUP that remove every open
/// temporary file before the process ends, so an interrupt leaves PATH as it was too.
/// A PATH that exists and is neither a regular file nor a directory (/dev/null, a FIFO,
/// a terminal) is written in place: renaming over it would replace the device.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();

  [[nodiscard]] std::ostream& stream() { return out_; }
  /// Flushes, closes and renames into place; throws std::runtime_error on failure.
  void commit();
  [[nodiscard]] const std::string& temporary_path() const { return tmp_; }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  int slot_ = -1;
  bool committed_ = false;
  bool direct_ = false;  // not a regular file: written in place, nothing renamed
};

}  // namespace washout::io
