#include "hierarch/sandbox/log_table.hpp"

#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace hierarch::sandbox {
namespace {

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double parseNumber(const std::string& text) {
  if (text.empty() || text == "nan") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return (end != text.c_str() && *end == '\0') ? x : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

LogTable LogTable::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the file");
  LogTable table;
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw std::runtime_error(path + ": no header line");
  table.names_ = splitFields(line);
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> fields = splitFields(line);
    if (fields.size() != table.names_.size())
      throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                               " fields, the header has " + std::to_string(table.names_.size()));
    for (const std::string& f : fields) table.values_.push_back(parseNumber(f));
  }
  return table;
}

int LogTable::column(const std::string& name) const {
  for (int c = 0; c < numColumns(); ++c)
    if (names_[c] == name) return c;
  return -1;
}

}  // namespace hierarch::sandbox
