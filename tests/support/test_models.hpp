#pragma once
// Robot models for tests: the project's own (sandbox/models) and the public
// ones under ../shared/models, which tests skip cleanly when absent.
#include <string>
#include <vector>

namespace hierarch::test {

struct ModelFile {
  std::string name;  ///< Short name, e.g. "kuka_lwr4".
  std::string path;
};

/// The project's models: kuka_lwr4 (fixed base) and humanoid32 (floating).
std::vector<ModelFile> projectModels();
std::string projectModel(const std::string& name);

/// Every ../shared/models/*/model.urdf, empty when the folder is absent.
std::vector<ModelFile> sharedModels();
bool sharedModelsPresent();
std::string sharedModelsDir();

/// Every model the rigid-body tests run on: the test robot (three_link), the
/// project's models and the public ones. The iCub (icub_genova04) is listed
/// even when ../shared/models is absent, with an empty path, so that a test
/// over every model reports it skipped (GTEST_SKIP) rather than silently
/// dropping it.
std::vector<ModelFile> everyModel();

/// A small URDF written by the tests: three links, fixed, revolute and
/// prismatic joints, a fixed end-effector frame, a full inertia tensor.
std::string testDataFile(const std::string& name);

}  // namespace hierarch::test
