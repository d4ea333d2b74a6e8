// The registry's error paths, against test-only plugin libraries
// (tests/registry/test_plugins, built into a directory the registry never
// searches by itself): unknown types, duplicate types, ABI mismatch, files
// that are not shared libraries, libraries without the entry point, loading
// a library twice. None of them may abort the process.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "hierarch/model.hpp"
#include "hierarch/problem/task.hpp"
#include "hierarch/qp/builtin_qp_backends.hpp"
#include "hierarch/qp/qp_backend.hpp"
#include "hierarch/registry/plugin_registry.hpp"
#include "support/test_models.hpp"

namespace hierarch {
namespace {

namespace fs = std::filesystem;

const std::string kDupA = HIERARCH_TEST_PLUGIN_DUP_A;
const std::string kDupB = HIERARCH_TEST_PLUGIN_DUP_B;
const std::string kAbi999 = HIERARCH_TEST_PLUGIN_ABI999;
const std::string kNoEntry = HIERARCH_TEST_PLUGIN_NO_ENTRY;
const std::string kNullInfo = HIERARCH_TEST_PLUGIN_NULL_INFO;
const std::string kThrowing = HIERARCH_TEST_PLUGIN_THROWING;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string fileName(const std::string& path) { return fs::path(path).filename().string(); }

bool hasType(const std::vector<std::string>& types, const std::string& type) {
  return std::find(types.begin(), types.end(), type) != types.end();
}

/// The message of the RegistryError `f` throws; fails the test when it throws none.
template <typename F>
std::string registryError(F&& f) {
  try {
    f();
  } catch (const RegistryError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a RegistryError";
  return "";
}

/// The load errors that mention `part`.
std::vector<std::string> errorsMentioning(const PluginRegistry& registry, const std::string& part) {
  std::vector<std::string> out;
  for (const std::string& e : registry.loadErrors())
    if (contains(e, part)) out.push_back(e);
  return out;
}

std::string allErrors(const PluginRegistry& registry) {
  std::string out;
  for (const std::string& e : registry.loadErrors()) out += "  " + e + "\n";
  return out;
}

/// What a task factory needs, on the kuka arm.
struct TaskEnvironment {
  TaskEnvironment()
      : model(buildModelFromUrdfFile(test::projectModel("kuka_lwr4"))),
        layout(model, {}),
        setup{model, layout, ConfigNode::loadString("{}", "task.yaml"), "t", 0.001} {}
  Model model;
  VariableLayout layout;
  TaskSetup setup;
};

/// A scratch directory, removed at the end of the test.
struct ScratchDirectory {
  ScratchDirectory()
      : path(fs::temp_directory_path() / ("hierarch_registry_test_" + std::to_string(::getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~ScratchDirectory() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  fs::path path;
};

std::unique_ptr<Task> dummyTask(const TaskSetup&) { return nullptr; }

TEST(PluginRegistry, UnknownTypeListsTheKnownTypesAndSuggestsTheClosest) {
  PluginRegistry registry;
  registry.addTask("posture", dummyTask);
  registry.addTask("cartesian", dummyTask);
  registry.addTask("joint-centering", dummyTask);
  TaskEnvironment env;

  const std::string typo = registryError([&] { registry.createTask("postrue", env.setup); });
  EXPECT_TRUE(contains(typo, "unknown task type 'postrue'")) << typo;
  EXPECT_TRUE(contains(typo, "(did you mean 'posture'?)")) << typo;
  EXPECT_TRUE(contains(typo, "known task types: cartesian, joint-centering, posture")) << typo;
  EXPECT_FALSE(contains(typo, "plugin problems")) << typo;  // none happened

  // Nothing close: the list, but no suggestion.
  const std::string far = registryError([&] { registry.createTask("quadratic-programming", env.setup); });
  EXPECT_TRUE(contains(far, "unknown task type 'quadratic-programming'")) << far;
  EXPECT_FALSE(contains(far, "did you mean")) << far;
  EXPECT_TRUE(contains(far, "known task types: cartesian, joint-centering, posture")) << far;

  // A kind with nothing registered says so.
  const std::string none = registryError([&] { registry.createQpBackend("active-set", ConfigNode()); });
  EXPECT_TRUE(contains(none, "unknown QP backend type 'active-set'")) << none;
  EXPECT_TRUE(contains(none, "known QP backend types: none")) << none;

  // The built-in QP backend.
  registerBuiltinQpBackends(registry);
  const std::string qp = registryError([&] { registry.createQpBackend("activeset", ConfigNode()); });
  EXPECT_TRUE(contains(qp, "(did you mean 'active-set'?)")) << qp;
  EXPECT_EQ(registry.providerOf("qp", "active-set"), "built-in");
}

TEST(PluginRegistry, DuplicateTypeFromASecondLibraryIsRecordedAndTheFirstKept) {
  TaskEnvironment env;
  for (const bool a_first : {true, false}) {
    SCOPED_TRACE(a_first ? "a then b" : "b then a");
    const std::string first = a_first ? kDupA : kDupB;
    const std::string second = a_first ? kDupB : kDupA;
    PluginRegistry registry;
    ASSERT_NO_THROW(registry.loadLibrary(first));
    EXPECT_TRUE(registry.loadErrors().empty()) << allErrors(registry);
    ASSERT_NO_THROW(registry.loadLibrary(second));  // a duplicate is not fatal

    ASSERT_EQ(registry.loadErrors().size(), 1u) << allErrors(registry);
    const std::string& error = registry.loadErrors().front();
    EXPECT_TRUE(contains(error, "duplicate task type 'shared-task'")) << error;
    EXPECT_TRUE(contains(error, "in " + fileName(second))) << error;
    EXPECT_TRUE(contains(error, "already registered by " + fileName(first))) << error;
    EXPECT_TRUE(contains(error, "keeping the first")) << error;

    // The first library's factory stays; the second's other types still register.
    EXPECT_EQ(registry.providerOf("task", "shared-task"), fileName(first));
    const std::unique_ptr<Task> task = registry.createTask("shared-task", env.setup);
    ASSERT_NE(task, nullptr);
    EXPECT_STREQ(task->type(), a_first ? "made-by-a" : "made-by-b");
    EXPECT_EQ(registry.providerOf("task", "only-in-a"), fileName(kDupA));
    EXPECT_EQ(registry.providerOf("task", "only-in-b"), fileName(kDupB));
    EXPECT_STREQ(registry.createTask("only-in-b", env.setup)->type(), "made-by-b");
  }
}

TEST(PluginRegistry, AbiMismatchNamesTheFileAndBothAbiNumbers) {
  PluginRegistry registry;
  const std::string error = registryError([&] { registry.loadLibrary(kAbi999); });
  EXPECT_TRUE(contains(error, "plugin '" + kAbi999 + "'")) << error;
  EXPECT_TRUE(contains(error, "plugin ABI 999")) << error;
  EXPECT_TRUE(contains(error, "this SDK has ABI " + std::to_string(HIERARCH_PLUGIN_ABI_VERSION))) << error;
  EXPECT_TRUE(contains(error, "rebuild the plugin")) << error;
  // Refused before its registration function ran.
  EXPECT_FALSE(hasType(registry.taskTypes(), "abi999-task"));
  EXPECT_TRUE(registry.loadErrors().empty()) << allErrors(registry);
  // Still refused on a second attempt (it was not recorded as loaded).
  EXPECT_TRUE(contains(registryError([&] { registry.loadLibrary(kAbi999); }), "plugin ABI 999"));
}

TEST(PluginRegistry, AFileThatIsNotASharedLibraryGivesDlerrorsText) {
  ScratchDirectory scratch;
  const std::string garbage = (scratch.path / "hierarch-plugin-garbage.so").string();
  std::ofstream(garbage) << "this is a text file, not an ELF shared object\n";

  // What the dynamic loader itself says about that file.
  ASSERT_EQ(dlopen(garbage.c_str(), RTLD_NOW | RTLD_LOCAL), nullptr);
  const char* raw = dlerror();
  ASSERT_NE(raw, nullptr);
  const std::string expected = raw;

  PluginRegistry registry;
  const std::string error = registryError([&] { registry.loadLibrary(garbage); });
  EXPECT_TRUE(contains(error, "plugin '" + garbage + "' failed to load: ")) << error;
  EXPECT_TRUE(contains(error, expected)) << error << "\nexpected dlerror: " << expected;

  const std::string missing = (scratch.path / "hierarch-plugin-missing.so").string();
  const std::string not_found = registryError([&] { registry.loadLibrary(missing); });
  EXPECT_TRUE(contains(not_found, "plugin '" + missing + "' failed to load: ")) << not_found;
  EXPECT_TRUE(contains(not_found, "No such file or directory")) << not_found;
}

TEST(PluginRegistry, ALibraryWithoutTheEntryPointIsAClearError) {
  PluginRegistry registry;
  const std::string error = registryError([&] { registry.loadLibrary(kNoEntry); });
  EXPECT_TRUE(contains(error, "plugin '" + kNoEntry + "' has no entry point 'hierarch_plugin_info'")) << error;
  EXPECT_TRUE(contains(error, "HIERARCH_PLUGIN")) << error;  // how to fix it

  const std::string null_info = registryError([&] { registry.loadLibrary(kNullInfo); });
  EXPECT_TRUE(contains(null_info, "plugin '" + kNullInfo + "'")) << null_info;
  EXPECT_TRUE(contains(null_info, "returned no registration function")) << null_info;
  EXPECT_TRUE(registry.taskTypes().empty());
}

TEST(PluginRegistry, LoadingTheSameLibraryTwiceIsANoOp) {
  ScratchDirectory scratch;
  const fs::path link = scratch.path / "hierarch-plugin-link.so";
  fs::create_symlink(kDupA, link);
  const std::string dotted = (fs::path(kDupA).parent_path() / "." / fileName(kDupA)).string();

  PluginRegistry registry;
  registry.loadLibrary(kDupA);
  const std::vector<std::string> types = registry.taskTypes();
  EXPECT_TRUE(hasType(types, "shared-task"));
  EXPECT_TRUE(hasType(types, "only-in-a"));
  // The same file again, under the same path, another spelling and a symbolic
  // link: nothing registered twice, so no duplicate-type errors either.
  for (const std::string& path : {kDupA, dotted, link.string()}) {
    SCOPED_TRACE(path);
    EXPECT_NO_THROW(registry.loadLibrary(path));
    EXPECT_TRUE(registry.loadErrors().empty()) << allErrors(registry);
    EXPECT_EQ(registry.taskTypes(), types);
    EXPECT_EQ(registry.providerOf("task", "shared-task"), fileName(kDupA));
  }
}

TEST(PluginRegistry, ATruncatedLibraryIsRefusedBeforeTheLoaderMapsIt) {
  // A real plugin cut at several lengths: the loader would map segments past
  // the end of the file and the process would die of SIGBUS.
  ScratchDirectory scratch;
  std::ifstream in(kDupA, std::ios::binary);
  const std::string whole((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(whole.size(), 4096u);
  PluginRegistry registry;
  for (const std::size_t length : {std::size_t{40}, std::size_t{200}, whole.size() / 2, whole.size() - 1}) {
    SCOPED_TRACE(length);
    const std::string cut = (scratch.path / ("hierarch-plugin-cut-" + std::to_string(length) + ".so")).string();
    std::ofstream(cut, std::ios::binary) << whole.substr(0, length);
    const std::string error = registryError([&] { registry.loadLibrary(cut); });
    EXPECT_TRUE(contains(error, "plugin '" + cut + "' failed to load: truncated")) << error;
  }
  EXPECT_TRUE(registry.taskTypes().empty());
  // The whole file still loads.
  const std::string copy = (scratch.path / "hierarch-plugin-copy.so").string();
  std::ofstream(copy, std::ios::binary) << whole;
  EXPECT_NO_THROW(registry.loadLibrary(copy));
  EXPECT_TRUE(hasType(registry.taskTypes(), "only-in-a"));
}

TEST(PluginRegistry, ARegistrationFunctionThatThrowsIsALoadErrorAndRegistersNothing) {
  PluginRegistry registry;
  registry.loadLibrary(kDupA);
  const std::string error = registryError([&] { registry.loadLibrary(kThrowing); });
  EXPECT_TRUE(contains(error, "plugin '" + kThrowing + "': its registration function threw: "
                              "cannot find my calibration table (none of its types is registered)")) << error;
  EXPECT_FALSE(hasType(registry.taskTypes(), "half-registered-task"));
  EXPECT_TRUE(hasType(registry.taskTypes(), "only-in-a"));  // what was there stays
  // Not recorded as loaded: a second attempt fails the same way.
  EXPECT_TRUE(contains(registryError([&] { registry.loadLibrary(kThrowing); }), "registration function threw"));
}

TEST(PluginRegistry, SearchPathFailuresAreRecordedAndNeverFatal) {
  ScratchDirectory scratch;
  std::ofstream(scratch.path / "hierarch-plugin-garbage.so") << "not a library\n";
  std::ofstream(scratch.path / "not-a-plugin.so") << "ignored: the name does not start with hierarch-plugin-\n";
  const std::string path = std::string(HIERARCH_TEST_PLUGIN_DIR) + "::" + scratch.path.string() + ":/no/such/dir";
  ASSERT_EQ(setenv("HIERARCH_PLUGIN_PATH", path.c_str(), 1), 0);

  const std::vector<std::string> dirs = PluginRegistry::searchPath();
  ASSERT_GE(dirs.size(), 3u);
  EXPECT_EQ(dirs[0], HIERARCH_TEST_PLUGIN_DIR);
  EXPECT_EQ(dirs[1], scratch.path.string());  // empty entries skipped
  EXPECT_EQ(dirs[2], "/no/such/dir");

  PluginRegistry registry;
  ASSERT_NO_THROW(registry.loadSearchPath());
  unsetenv("HIERARCH_PLUGIN_PATH");

  // One error per bad file, naming it.
  const std::vector<std::string> abi = errorsMentioning(registry, fileName(kAbi999));
  ASSERT_EQ(abi.size(), 1u) << allErrors(registry);
  EXPECT_TRUE(contains(abi[0], "plugin ABI 999")) << abi[0];
  const std::vector<std::string> no_entry = errorsMentioning(registry, fileName(kNoEntry));
  ASSERT_EQ(no_entry.size(), 1u) << allErrors(registry);
  EXPECT_TRUE(contains(no_entry[0], "no entry point")) << no_entry[0];
  EXPECT_EQ(errorsMentioning(registry, fileName(kNullInfo)).size(), 1u) << allErrors(registry);
  const std::vector<std::string> throwing = errorsMentioning(registry, fileName(kThrowing));
  ASSERT_EQ(throwing.size(), 1u) << allErrors(registry);
  EXPECT_TRUE(contains(throwing[0], "registration function threw")) << throwing[0];
  EXPECT_FALSE(hasType(registry.taskTypes(), "half-registered-task"));
  const std::vector<std::string> garbage = errorsMentioning(registry, "hierarch-plugin-garbage.so");
  ASSERT_EQ(garbage.size(), 1u) << allErrors(registry);
  EXPECT_TRUE(contains(garbage[0], "failed to load")) << garbage[0];
  EXPECT_TRUE(errorsMentioning(registry, "not-a-plugin.so").empty()) << allErrors(registry);
  // Files of a directory load in name order: dup-a before dup-b.
  const std::vector<std::string> duplicate = errorsMentioning(registry, "duplicate task type 'shared-task'");
  ASSERT_EQ(duplicate.size(), 1u) << allErrors(registry);
  EXPECT_TRUE(contains(duplicate[0], fileName(kDupA)) && contains(duplicate[0], fileName(kDupB))) << duplicate[0];
  EXPECT_EQ(registry.providerOf("task", "shared-task"), fileName(kDupA));
  EXPECT_TRUE(hasType(registry.taskTypes(), "only-in-b"));
  EXPECT_FALSE(hasType(registry.taskTypes(), "abi999-task"));

  // An unknown type then also reports what went wrong while loading.
  TaskEnvironment env;
  const std::string unknown = registryError([&] { registry.createTask("only-in-c", env.setup); });
  EXPECT_TRUE(contains(unknown, "unknown task type 'only-in-c'")) << unknown;
  EXPECT_TRUE(contains(unknown, "did you mean")) << unknown;
  EXPECT_TRUE(contains(unknown, "plugin problems: ")) << unknown;
  EXPECT_TRUE(contains(unknown, "plugin ABI 999")) << unknown;

  // Loading the path again: loaded libraries are not registered twice (no new
  // duplicate error); the failed ones are tried again and fail again.
  ASSERT_EQ(setenv("HIERARCH_PLUGIN_PATH", path.c_str(), 1), 0);
  ASSERT_NO_THROW(registry.loadSearchPath());
  unsetenv("HIERARCH_PLUGIN_PATH");
  EXPECT_EQ(errorsMentioning(registry, "duplicate task type 'shared-task'").size(), 1u) << allErrors(registry);
  EXPECT_EQ(errorsMentioning(registry, fileName(kAbi999)).size(), 2u) << allErrors(registry);
}

}  // namespace
}  // namespace hierarch
