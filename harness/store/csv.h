// CSV as the committed results use it (harness/README.md, "Results as CSV"): RFC 4180 fields, one record per
// line ending in LF (CRLF is read too), and a NULL that differs from an empty text: an unquoted empty field is
// NULL, a quoted one ("") is the empty string (the convention of PostgreSQL's COPY ... CSV).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace harness {

// One field: nullopt is NULL.
using CsvField = std::optional<std::string>;

// The field as written: nothing for NULL, "" for the empty string, quoted when it holds , " CR or LF.
std::string CsvEncode(const CsvField& field);
// The record as one line, LF included.
std::string CsvLine(const std::vector<CsvField>& fields);

// Reads the records of one file held in memory. Errors are UsageError "PATH:LINE: what".
class CsvReader {
 public:
  CsvReader(std::string text, std::string path);
  // The next record into `fields`; false at the end of the text. Throws on a quote that is never closed, text
  // after a closing quote, or a last record that does not end in a newline (a truncated file).
  bool Next(std::vector<CsvField>* fields);
  // The line the last record began on, from 1.
  int line() const { return record_line_; }
  const std::string& path() const { return path_; }
  // "PATH:LINE" of the last record, for messages.
  std::string Where() const;

 private:
  std::string text_;
  std::string path_;
  size_t pos_ = 0;
  int line_ = 1;           // line of text_[pos_]
  int record_line_ = 0;
};

}  // namespace harness
