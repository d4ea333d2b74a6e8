#pragma once
// A test fixture over test::everyModel(): the model, built with mimic joints
// as independent joints (JVRC-1's fingers), and random states. A model whose
// file is absent (the iCub without ../shared/models) is skipped.
#include <gtest/gtest.h>

#include <random>

#include "hierarch/model.hpp"
#include "support/test_models.hpp"

namespace hierarch::test {

class EveryModel : public ::testing::TestWithParam<ModelFile> {
 protected:
  void SetUp() override {
    if (GetParam().path.empty()) GTEST_SKIP() << GetParam().name << ": no model at " << sharedModelsDir();
    UrdfModelOptions options;
    options.mimic_joints = UrdfModelOptions::MimicJoints::Independent;
    model_ = buildModelFromUrdfFile(GetParam().path, options);
  }
  VectorX randomVector(int n, double amplitude) {
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    VectorX x(n);
    for (int i = 0; i < n; ++i) x[i] = u(rng_);
    return x;
  }
  VectorX randomQ() { return randomConfiguration(model_, rng_); }
  Model model_;
  std::mt19937 rng_{2026};
};

inline std::string modelName(const ::testing::TestParamInfo<ModelFile>& info) { return info.param.name; }

}  // namespace hierarch::test
