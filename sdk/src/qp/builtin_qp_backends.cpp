#include "hierarch/qp/builtin_qp_backends.hpp"

#include <memory>

#include "hierarch/qp/active_set_qp.hpp"
#include "hierarch/qp/qp_options_reader.hpp"
#include "hierarch/registry/plugin_api.hpp"

namespace hierarch {

void registerBuiltinQpBackends(PluginRegistrar& registrar) {
  registrar.addQpBackend("active-set", [](const ConfigNode& options) -> std::unique_ptr<QpBackend> {
    auto backend = std::make_unique<ActiveSetQp>();
    readQpOptions(options, backend->options);
    if (options.valid()) {
      backend->warm_start = options.get<bool>("warm_start", backend->warm_start);
      backend->null_space_check = options.get<bool>("null_space_check", backend->null_space_check);
      options.checkNoUnknownKeys();
    }
    return backend;
  });
}

}  // namespace hierarch
