// Every log.csv row describes one control instant (docs/sandbox.md, "The log"):
// the poses of a row (ee_*, obstacle_distance) are those of the row's joint
// positions q, not of the state after the step. A row mixing the instants
// before and after the step is off by v dt (up to 4.4e-4 m here), far above
// the tolerance (2e-8 m, the 9 digits of log.csv).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hierarch/model.hpp"
#include "hierarch/problem/controller.hpp"
#include "hierarch/sandbox/scenario.hpp"
#include "support/scenario_run.hpp"

namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  }
};

Csv readCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream names(line);
  for (std::string cell; std::getline(names, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

TEST(LogInstant, PosesOfARowAreThoseOfItsJointPositions) {
  const hierarch::sandbox::RunResult r = hierarch::test::runShippedScenario("k1_priority_switching", 0.5);
  const hierarch::sandbox::Scenario scenario =
      hierarch::sandbox::loadScenario(std::string(HIERARCH_SCENARIOS_DIR) + "/k1_priority_switching.yaml");
  const auto controller = hierarch::Controller::fromConfig(scenario.controller);
  const hierarch::Model& model = controller->model();
  hierarch::Data data(model);
  const int ee = model.frameIndex(scenario.obstacle_frame);
  ASSERT_GE(ee, 0);
  hierarch::Vector3 normal = hierarch::Vector3::UnitZ();
  double offset = 0.0;
  for (const auto& object : scenario.scene)
    if (object.name == scenario.obstacle_object) normal = object.normal, offset = object.offset;

  const Csv log = readCsv(r.log_csv);
  ASSERT_EQ(log.rows.size(), 500u);
  std::vector<int> q_cols(model.nq, -1);
  for (const hierarch::Body& b : model.bodies)
    if (b.nq == 1) q_cols[b.idx_q] = log.column("q_" + b.joint_name);
  const int x = log.column("ee_x"), distance = log.column("obstacle_distance");
  ASSERT_GE(x, 0);
  ASSERT_GE(distance, 0);
  double worst = 0.0, largest_move = 0.0;
  hierarch::VectorX q(model.nq);
  for (std::size_t k = 0; k < log.rows.size(); ++k) {
    const std::vector<double>& row = log.rows[k];
    for (int i = 0; i < model.nq; ++i) q[i] = row[q_cols[i]];
    hierarch::forwardKinematics(model, data, q);
    const hierarch::Vector3 p = data.oMf[ee].translation;
    const hierarch::Vector3 logged(row[x], row[x + 1], row[x + 2]);
    worst = std::max({worst, (logged - p).norm(), std::abs(row[distance] - (normal.dot(p) - offset))});
    if (k > 0)
      largest_move = std::max(largest_move, (logged - hierarch::Vector3(log.rows[k - 1][x], log.rows[k - 1][x + 1],
                                                                          log.rows[k - 1][x + 2])).norm());
  }
  // log.csv keeps 9 significant digits: a few 1e-9 m from the rounding of q and of the pose.
  EXPECT_LT(worst, 2e-8) << "a row's end-effector pose is not the one of its q";
  // The arm moves enough (4.4e-4 m in a period, measured) that a pose read after the step would be caught.
  EXPECT_GT(largest_move, 1e-5);
}

}  // namespace
