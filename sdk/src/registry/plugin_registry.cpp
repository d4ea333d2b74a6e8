#include "hierarch/registry/plugin_registry.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <mutex>
#include <stdexcept>

#include "elf_layout_check.hpp"
#include "hierarch/config/closest_name.hpp"
#include "hierarch/qp/builtin_qp_backends.hpp"
#include "hierarch/qp/qp_backend.hpp"
#include "hierarch/problem/constraint.hpp"
#include "hierarch/problem/hierarchy_solver.hpp"
#include "hierarch/problem/task.hpp"

#ifndef HIERARCH_INSTALL_PLUGIN_DIR
#define HIERARCH_INSTALL_PLUGIN_DIR "/usr/local/lib/hierarch/plugins"
#endif

namespace hierarch {
namespace fs = std::filesystem;

namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

template <typename Map>
std::vector<std::string> keysOf(const Map& table) {
  std::vector<std::string> out;
  for (const auto& kv : table) out.push_back(kv.first);
  return out;
}

template <typename Map>
void eraseProvidedBy(Map& table, const std::string& provider) {
  for (auto it = table.begin(); it != table.end();) it = it->second.provider == provider ? table.erase(it) : std::next(it);
}

std::string libraryDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&libraryDirectory), &info) == 0 || info.dli_fname == nullptr) return "";
  return fs::path(info.dli_fname).parent_path().string();
}

}  // namespace

PluginRegistry& PluginRegistry::global() {
  static PluginRegistry registry;
  static std::once_flag loaded;
  std::call_once(loaded, [] {
    registerBuiltinQpBackends(registry);
    registry.loadSearchPath();
  });
  return registry;
}

std::vector<std::string> PluginRegistry::searchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("HIERARCH_PLUGIN_PATH")) {
    std::string path = env;
    std::size_t start = 0;
    while (start <= path.size()) {
      const std::size_t end = std::min(path.find(':', start), path.size());
      if (end > start) dirs.push_back(path.substr(start, end - start));
      start = end + 1;
    }
  }
  const std::string lib_dir = libraryDirectory();
  if (!lib_dir.empty()) dirs.push_back(lib_dir + "/hierarch/plugins");
  dirs.push_back(HIERARCH_INSTALL_PLUGIN_DIR);
  return dirs;
}

void PluginRegistry::loadSearchPath() {
  for (const std::string& dir : searchPath()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<std::string> files;
    for (const fs::directory_entry& entry : fs::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("hierarch-plugin-", 0) == 0 && entry.path().extension() == ".so") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    for (const std::string& file : files) {
      try {
        loadLibrary(file);
      } catch (const RegistryError& e) {
        load_errors_.push_back(e.what());
      }
    }
  }
}

void PluginRegistry::loadLibrary(const std::string& path) {
  std::error_code ec;
  const std::string canonical = fs::weakly_canonical(path, ec).string();
  const std::string key = canonical.empty() ? path : canonical;
  if (std::find(loaded_files_.begin(), loaded_files_.end(), key) != loaded_files_.end()) return;
  // A truncated library would be mapped and then fault (SIGBUS) on first touch.
  const std::string layout = elfLayoutProblem(path);
  if (!layout.empty()) throw RegistryError("plugin '" + path + "' failed to load: " + layout);
  // Plugins stay loaded for the life of the process: objects they created may outlive any registry.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw RegistryError("plugin '" + path + "' failed to load: " + (why != nullptr ? why : "unknown dlopen error"));
  }
  using InfoFunction = const HierarchPluginInfo* (*)();
  const auto info_fn = reinterpret_cast<InfoFunction>(dlsym(handle, "hierarch_plugin_info"));
  if (info_fn == nullptr) {
    dlclose(handle);
    throw RegistryError("plugin '" + path + "' has no entry point 'hierarch_plugin_info' (write it with HIERARCH_PLUGIN)");
  }
  const HierarchPluginInfo* info = info_fn();
  if (info == nullptr || info->register_factories == nullptr) {
    dlclose(handle);
    throw RegistryError("plugin '" + path + "': its entry point returned no registration function");
  }
  if (info->abi_version != HIERARCH_PLUGIN_ABI_VERSION) {
    const int abi = info->abi_version;
    dlclose(handle);
    throw RegistryError("plugin '" + path + "' was built against plugin ABI " + std::to_string(abi) +
                        ", this SDK has ABI " + std::to_string(HIERARCH_PLUGIN_ABI_VERSION) + ": rebuild the plugin");
  }
  current_provider_ = fs::path(path).filename().string();
  std::string failure;
  try {
    info->register_factories(*this);
  } catch (const std::exception& e) {
    failure = e.what();
  } catch (...) {
    failure = "an exception that is not a std::exception";
  }
  if (!failure.empty()) {
    // Nothing of a half-registered plugin stays; the library itself stays
    // mapped (code of a registration that threw may still be referenced).
    eraseProvidedBy(tasks_, current_provider_);
    eraseProvidedBy(constraints_, current_provider_);
    eraseProvidedBy(solvers_, current_provider_);
    eraseProvidedBy(qp_backends_, current_provider_);
    current_provider_ = "built-in";
    throw RegistryError("plugin '" + path + "': its registration function threw: " + failure +
                        " (none of its types is registered)");
  }
  current_provider_ = "built-in";
  loaded_files_.push_back(key);
}

template <typename Factory>
void PluginRegistry::add(const char* kind, std::map<std::string, Entry<Factory>>& table, const std::string& type,
                         Factory factory) {
  const auto it = table.find(type);
  if (it != table.end()) {
    load_errors_.push_back(std::string("duplicate ") + kind + " type '" + type + "' in " + current_provider_ +
                           " (already registered by " + it->second.provider + "); keeping the first");
    return;
  }
  table.emplace(type, Entry<Factory>{std::move(factory), current_provider_});
}

template <typename Factory>
const Factory& PluginRegistry::find(const char* kind, const std::map<std::string, Entry<Factory>>& table,
                                    const std::string& type) const {
  const auto it = table.find(type);
  if (it != table.end()) return it->second.factory;
  const std::vector<std::string> known = keysOf(table);
  std::string message = std::string("unknown ") + kind + " type '" + type + "'" + closestNameSuffix(type, known) +
                        "; known " + kind + " types: " + joinNames(known);
  if (!load_errors_.empty()) message += "; plugin problems: " + joinNames(load_errors_);
  throw RegistryError(message);
}

void PluginRegistry::addTask(const std::string& type, TaskFactory f) { add("task", tasks_, type, std::move(f)); }
void PluginRegistry::addConstraint(const std::string& type, ConstraintFactory f) {
  add("constraint", constraints_, type, std::move(f));
}
void PluginRegistry::addSolver(const std::string& type, SolverFactory f) { add("solver", solvers_, type, std::move(f)); }
void PluginRegistry::addQpBackend(const std::string& type, QpBackendFactory f) {
  add("QP backend", qp_backends_, type, std::move(f));
}

std::unique_ptr<Task> PluginRegistry::createTask(const std::string& type, const TaskSetup& setup) const {
  return find("task", tasks_, type)(setup);
}
std::unique_ptr<Constraint> PluginRegistry::createConstraint(const std::string& type,
                                                             const ConstraintSetup& setup) const {
  return find("constraint", constraints_, type)(setup);
}
std::unique_ptr<HierarchySolver> PluginRegistry::createSolver(const std::string& type, const SolverSetup& setup) const {
  return find("solver", solvers_, type)(setup);
}
std::unique_ptr<QpBackend> PluginRegistry::createQpBackend(const std::string& type, const ConfigNode& options) const {
  return find("QP backend", qp_backends_, type)(options);
}

std::vector<std::string> PluginRegistry::taskTypes() const { return keysOf(tasks_); }
std::vector<std::string> PluginRegistry::constraintTypes() const { return keysOf(constraints_); }
std::vector<std::string> PluginRegistry::solverTypes() const { return keysOf(solvers_); }
std::vector<std::string> PluginRegistry::qpBackendTypes() const { return keysOf(qp_backends_); }

std::string PluginRegistry::providerOf(const std::string& kind, const std::string& type) const {
  auto lookup = [&](const auto& table) -> std::string {
    const auto it = table.find(type);
    return it == table.end() ? "" : it->second.provider;
  };
  if (kind == "task") return lookup(tasks_);
  if (kind == "constraint") return lookup(constraints_);
  if (kind == "solver") return lookup(solvers_);
  if (kind == "qp") return lookup(qp_backends_);
  return "";
}

}  // namespace hierarch
