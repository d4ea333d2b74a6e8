#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "hierarch/io/json_writer.hpp"
#include "hierarch/sandbox/model_check.hpp"
#include "model_options.hpp"

namespace hierarch::cli {

const char* const kModelCheckUsage =
    "hierarch model check URDF [--floating|--fixed] [--samples N] [--seed S] [--json]\n"
    "  Compares mass matrix, nonlinear effects, forward and inverse dynamics with Bullet's\n"
    "  articulated-body algorithm (tolerance 1e-8, normwise relative) and every Jacobian,\n"
    "  drift and the centroidal map with central finite differences (1e-6).\n"
    "  Exit code 0 when every quantity is within tolerance, 1 otherwise, 2 on bad input.\n";

int runModelCheck(const std::vector<std::string>& args) {
  const CommandLine cl =
      parseCommandLine(args, {"--floating", "--fixed", "--json"}, {"--samples", "--seed"});
  sandbox::ModelCheckOptions options;
  options.base = baseChoice(cl);
  options.samples = cl.intOption("--samples", 100);
  options.seed = static_cast<unsigned>(cl.intOption("--seed", 1));
  if (options.samples < 1) throw UsageError("--samples must be at least 1");
  const sandbox::ModelCheckReport report = sandbox::runModelCheck(singleUrdf(cl), options);

  if (cl.has("--json")) {
    JsonWriter w;
    w.beginObject();
    w.key("urdf").value(report.urdf).key("model").value(report.model_name);
    w.key("base").value(report.floating_base ? "floating" : "fixed");
    w.key("nv").value(report.nv).key("mass").value(report.mass).key("samples").value(report.samples);
    w.key("max_rel_err").beginObject();
    w.key("mass_matrix").value(report.mass_matrix).key("bias").value(report.bias);
    w.key("forward_dynamics").value(report.forward_dynamics);
    w.key("jacobian_fd").value(report.jacobian_fd).key("com_jacobian_fd").value(report.com_jacobian_fd);
    w.key("centroidal_fd").value(report.centroidal_fd);
    w.endObject();
    w.key("checks").beginObject();
    for (const auto& [name, check] : report.table())
      w.key(name).beginObject().key("max_rel_err").value(check.first).key("tolerance").value(check.second).endObject();
    w.key("min_mass_matrix_eigenvalue").value(report.min_mass_eigenvalue);
    w.endObject();
    w.key("pass").value(report.pass);
    w.endObject();
    std::cout << w.str();
  } else {
    std::printf("%s: %s, %s base, nv = %d, %d frames, %.4g kg, %d samples (seed %u)\n", report.urdf.c_str(),
                report.model_name.c_str(), report.floating_base ? "floating" : "fixed", report.nv, report.frames,
                report.mass, report.samples, options.seed);
    std::printf("  %-18s %12s %12s\n", "quantity", "max rel err", "tolerance");
    for (const auto& [name, check] : report.table())
      std::printf("  %-18s %12.3e %12.1e  %s\n", name.c_str(), check.first, check.second,
                  check.first <= check.second ? "ok" : "FAIL");
    std::printf("  %-18s %12.3e %12s  %s\n", "min eig(M)", report.min_mass_eigenvalue, "> 0",
                report.min_mass_eigenvalue > 0 ? "ok" : "FAIL");
    std::printf("%s\n", report.pass ? "PASS" : "FAIL");
  }
  return report.pass ? 0 : 1;
}

}  // namespace hierarch::cli
