#pragma once
// The per-period record of a run: named columns, rows preallocated for the
// whole run (appending a row never allocates), written as CSV at the end.
#include <string>
#include <vector>

namespace hierarch::sandbox {

class SimulationLog {
 public:
  /// Adds a column (before reserve()); returns its index.
  int addColumn(const std::string& name);
  int numColumns() const { return static_cast<int>(names_.size()); }
  const std::string& columnName(int c) const { return names_[c]; }
  int column(const std::string& name) const;  ///< -1 when absent

  /// Allocates `rows` rows (filled with NaN).
  void reserve(int rows);
  int capacity() const { return capacity_; }
  /// The next row (NaN-filled), or nullptr when the capacity is reached.
  double* appendRow();
  int numRows() const { return rows_; }
  double& at(int row, int c) { return data_[static_cast<std::size_t>(row) * names_.size() + c]; }
  double at(int row, int c) const { return data_[static_cast<std::size_t>(row) * names_.size() + c]; }

  /// Writes the header and every row (%.9g); throws std::runtime_error on I/O failure.
  void writeCsv(const std::string& path) const;

 private:
  std::vector<std::string> names_;
  std::vector<double> data_;
  int capacity_ = 0, rows_ = 0;
};

}  // namespace hierarch::sandbox
