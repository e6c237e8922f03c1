#include "harness/store/csv.h"

#include <fmt/format.h>

#include "harness/api/errors.h"

namespace harness {

std::string CsvEncode(const CsvField& field) {
  if (!field) return "";
  const std::string& s = *field;
  if (!s.empty() && s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string CsvLine(const std::vector<CsvField>& fields) {
  std::string line;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += CsvEncode(fields[i]);
  }
  line += '\n';
  return line;
}

CsvReader::CsvReader(std::string text, std::string path) : text_(std::move(text)), path_(std::move(path)) {}

std::string CsvReader::Where() const { return fmt::format("{}:{}", path_, record_line_); }

bool CsvReader::Next(std::vector<CsvField>* fields) {
  fields->clear();
  if (pos_ >= text_.size()) return false;
  record_line_ = line_;
  for (;;) {
    if (text_[pos_] == '"') {
      std::string value;
      for (++pos_;; ++pos_) {
        if (pos_ >= text_.size())
          throw UsageError(fmt::format("{}: a quoted field is never closed (truncated file?)", Where()));
        const char c = text_[pos_];
        if (c == '"' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '"') {
          value += '"';
          ++pos_;
        } else if (c == '"') {
          ++pos_;
          break;
        } else {
          line_ += c == '\n';
          value += c;
        }
      }
      fields->push_back(std::move(value));
    } else {
      const size_t end = std::min(text_.find_first_of(",\"\r\n", pos_), text_.size());
      if (end < text_.size() && text_[end] == '"')
        throw UsageError(fmt::format("{}: a quote inside an unquoted field (field {})", Where(), fields->size() + 1));
      fields->push_back(end == pos_ ? CsvField() : CsvField(text_.substr(pos_, end - pos_)));
      pos_ = end;
    }
    if (pos_ >= text_.size())
      throw UsageError(fmt::format("{}: the last line does not end in a newline (truncated file?)", Where()));
    const char c = text_[pos_];
    if (c == ',') {
      ++pos_;
      if (pos_ >= text_.size())
        throw UsageError(fmt::format("{}: the last line does not end in a newline (truncated file?)", Where()));
      continue;
    }
    const bool lf = c == '\n', crlf = c == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n';
    if (!lf && !crlf)
      throw UsageError(fmt::format("{}: text after the closing quote of field {}", Where(), fields->size()));
    pos_ += crlf ? 2 : 1;
    ++line_;
    return true;
  }
}

}  // namespace harness
