#pragma once
// A run's log.csv read back: the column names and the values row by row
// ("nan" and empty fields read as NaN). For the replay page of an existing run.
#include <stdexcept>
#include <string>
#include <vector>

namespace hierarch::sandbox {

class LogTable {
 public:
  /// Throws std::runtime_error naming the file (and line) when it cannot be
  /// read, has no header or a row of another width.
  static LogTable read(const std::string& path);

  int numColumns() const { return static_cast<int>(names_.size()); }
  int numRows() const { return numColumns() == 0 ? 0 : static_cast<int>(values_.size() / names_.size()); }
  const std::string& columnName(int c) const { return names_[c]; }
  int column(const std::string& name) const;  ///< -1 when absent
  double at(int row, int c) const { return values_[static_cast<std::size_t>(row) * names_.size() + c]; }

 private:
  std::vector<std::string> names_;
  std::vector<double> values_;
};

}  // namespace hierarch::sandbox
