#include "hierarch/sandbox/simulation_log.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace hierarch::sandbox {

int SimulationLog::addColumn(const std::string& name) {
  names_.push_back(name);
  return numColumns() - 1;
}

int SimulationLog::column(const std::string& name) const {
  for (int c = 0; c < numColumns(); ++c)
    if (names_[c] == name) return c;
  return -1;
}

void SimulationLog::reserve(int rows) {
  capacity_ = rows;
  rows_ = 0;
  data_.assign(static_cast<std::size_t>(rows) * names_.size(), std::numeric_limits<double>::quiet_NaN());
}

double* SimulationLog::appendRow() {
  if (rows_ >= capacity_) return nullptr;
  return &data_[static_cast<std::size_t>(rows_++) * names_.size()];
}

void SimulationLog::writeCsv(const std::string& path) const {
  FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path + ": cannot write the file");
  for (int c = 0; c < numColumns(); ++c) std::fprintf(f, "%s%s", c ? "," : "", names_[c].c_str());
  std::fprintf(f, "\n");
  for (int r = 0; r < rows_; ++r) {
    for (int c = 0; c < numColumns(); ++c) {
      const double x = at(r, c);
      if (std::isfinite(x))
        std::fprintf(f, "%s%.9g", c ? "," : "", x);
      else
        std::fprintf(f, "%s", c ? ",nan" : "nan");
    }
    std::fprintf(f, "\n");
  }
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write error");
}

}  // namespace hierarch::sandbox
