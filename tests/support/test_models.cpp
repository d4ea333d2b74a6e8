#include "support/test_models.hpp"

#include <algorithm>
#include <filesystem>

namespace hierarch::test {

namespace fs = std::filesystem;

std::vector<ModelFile> projectModels() {
  return {{"kuka_lwr4", projectModel("kuka_lwr4")}, {"humanoid32", projectModel("humanoid32")}};
}

std::string projectModel(const std::string& name) {
  return std::string(HIERARCH_PROJECT_MODELS_DIR) + "/" + name + ".urdf";
}

std::string sharedModelsDir() { return HIERARCH_SHARED_MODELS_DIR; }

bool sharedModelsPresent() { return fs::is_directory(sharedModelsDir()); }

std::vector<ModelFile> sharedModels() {
  std::vector<ModelFile> out;
  if (!sharedModelsPresent()) return out;
  for (const fs::directory_entry& entry : fs::directory_iterator(sharedModelsDir())) {
    const fs::path urdf = entry.path() / "model.urdf";
    if (entry.is_directory() && fs::exists(urdf)) out.push_back({entry.path().filename().string(), urdf.string()});
  }
  std::sort(out.begin(), out.end(), [](const ModelFile& a, const ModelFile& b) { return a.name < b.name; });
  return out;
}

std::vector<ModelFile> everyModel() {
  std::vector<ModelFile> out = {{"three_link", testDataFile("three_link.urdf")}};
  for (const ModelFile& m : projectModels()) out.push_back(m);
  const std::vector<ModelFile> shared = sharedModels();
  out.insert(out.end(), shared.begin(), shared.end());
  if (shared.empty()) out.push_back({"icub_genova04", ""});
  return out;
}

std::string testDataFile(const std::string& name) { return std::string(HIERARCH_TEST_DATA_DIR) + "/" + name; }

}  // namespace hierarch::test
