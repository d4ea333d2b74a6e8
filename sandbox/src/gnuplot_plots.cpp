#include "hierarch/sandbox/gnuplot_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace hierarch::sandbox {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string title(const SimulationLog& log, int c) {
  return log.columnName(c);  // the terminal is noenhanced: no markup in names
}

/// "plot" clause for a set of columns against time (column 1).
std::string series(const std::string& data, const SimulationLog& log, const std::vector<int>& cols) {
  std::ostringstream s;
  for (std::size_t k = 0; k < cols.size(); ++k)
    s << (k ? ", " : "") << data << " using 1:" << cols[k] + 1 << " with lines title " << quoted(title(log, cols[k]));
  return s.str();
}

/// Dashed +-bound lines (distinct values only).
std::string bounds(const VectorX& limit) {
  std::ostringstream s;
  std::vector<double> seen;
  for (int k = 0; k < limit.size(); ++k) {
    const double b = limit[k];
    if (!std::isfinite(b)) continue;
    bool dup = false;
    for (const double x : seen) dup = dup || std::abs(x - b) < 1e-12;
    if (dup) continue;
    seen.push_back(b);
    s << ", " << b << " with lines dt 2 lc rgb 'black' title " << quoted(seen.size() == 1 ? "bounds" : "")
      << ", " << -b << " with lines dt 2 lc rgb 'black' notitle";
  }
  return s.str();
}

/// Red marks at the top of the panel where status_ok is 0 (failed steps).
std::string failedSteps(const std::string& data, int status_col) {
  if (status_col < 0) return "";
  std::ostringstream s;
  s << ", " << data << " using 1:(column(" << status_col + 1
    << ") == 0 ? 0.97 : NaN) axes x1y2 with points pt 7 ps 0.4 lc rgb 'red' title 'failed step'";
  return s.str();
}

/// Dashed lines at each distinct finite lower and upper limit.
std::string limitLines(const VectorX& lower, const VectorX& upper) {
  std::ostringstream s;
  std::vector<double> seen;
  for (const VectorX* side : {&lower, &upper})
    for (int k = 0; k < side->size(); ++k) {
      const double b = (*side)[k];
      if (!std::isfinite(b) || std::any_of(seen.begin(), seen.end(), [b](double x) { return std::abs(x - b) < 1e-12; }))
        continue;
      seen.push_back(b);
      s << ", " << b << " with lines dt 2 lc rgb 'black' " << (seen.size() == 1 ? "title 'limits'" : "notitle");
    }
  return s.str();
}

}  // namespace

PlotResult drawPlots(const PlotRequest& r) {
  PlotResult result;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    result.warning = "gnuplot not found: plots skipped";
    return result;
  }
  const bool cairo = std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0;
  const std::filesystem::path dir = std::filesystem::absolute(r.directory);
  const std::string data = quoted((dir / "log.csv").string());
  const SimulationLog& log = *r.log;
  std::ostringstream gp;
  gp << "set datafile separator ','\nset datafile columnheaders\nset grid\nset key outside right\n"
     << "set terminal " << (cairo ? "pngcairo" : "png") << " size 1280,720 noenhanced\n";
  auto output = [&](const std::string& name) {
    const std::string path = (dir / name).string();
    gp << "set output " << quoted(path) << "\n";
    result.files.push_back(path);
  };
  // 1. Task errors and alphas.
  output("task_errors.png");
  gp << "set multiplot layout 2,1 title " << quoted(r.title) << "\n"
     << "set ylabel 'task error norm'\nset xlabel ''\nset y2range [0:1]\nplot " << series(data, log, r.task_errors)
     << failedSteps(data, r.status_ok) << "\n"
     << "set ylabel 'alpha'\nset xlabel 'time (s)'\nset yrange [-0.05:1.05]\n";
  if (!r.alphas.empty())
    gp << "plot " << series(data, log, r.alphas) << "\n";
  else
    gp << "set label 1 'no alphas (not a GHC solver)' at graph 0.5,0.5 center\nplot NaN notitle\nunset label 1\n";
  gp << "unset yrange\nunset multiplot\n";
  // 2. Joint positions against their limits, velocities, torques.
  if (!r.positions.empty()) {
    output("joint_positions.png");
    gp << "set title 'joint positions (dashed: URDF limits)'\nset xlabel 'time (s)'\nset ylabel 'rad'\nplot "
       << series(data, log, r.positions) << limitLines(r.position_lower, r.position_upper) << "\n";
  }
  output("joint_velocities.png");
  gp << "set title 'joint velocities'\nset xlabel 'time (s)'\nset ylabel 'rad/s'\nplot "
     << series(data, log, r.velocities) << bounds(r.velocity_limit) << "\n";
  output("torques.png");
  gp << "set title 'joint torques'\nset ylabel 'N m'\nplot " << series(data, log, r.torques) << bounds(r.torque_limit)
     << "\n";
  // 4. End-effector path.
  if (r.ee_x >= 0 && r.ee_z >= 0) {
    output("ee_path.png");
    gp << "set title " << quoted(r.ee_frame + " path (x-z)") << "\nset xlabel 'x (m)'\nset ylabel 'z (m)'\n"
       << "set size ratio -1\nplot " << data << " using " << r.ee_x + 1 << ":" << r.ee_z + 1
       << " with lines title " << quoted(r.ee_frame) << "\nset size noratio\n";
  }
  gp << "set xlabel 'time (s)'\n";
  // 5. Obstacle distance.
  if (r.distance >= 0) {
    output("obstacle_distance.png");
    gp << "set title 'obstacle distance'\nset ylabel 'm'\nplot " << data << " using 1:" << r.distance + 1
       << " with lines title 'distance', " << r.min_distance << " with lines dt 2 lc rgb 'red' title 'min distance'\n";
  }
  // 6. Contact force against its reference.
  if (r.contact_force >= 0) {
    output("contact_force.png");
    gp << "set title 'contact force'\nset ylabel 'N'\nplot " << data << " using 1:" << r.contact_force + 1
       << " with lines title 'measured', " << r.force_reference << " with lines dt 2 title 'reference'\n";
  }
  // 6b. Estimated contact force (F/T sensors) against Bullet's.
  if (r.estimated_force >= 0) {
    output("wrench_estimation.png");
    gp << "set title 'contact force: estimated from the F/T sensors vs Bullet'\nset ylabel 'N'\nplot ";
    const char* axis[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k)
      gp << (k ? ", " : "") << data << " using 1:" << r.estimated_force + k + 1 << " with lines lw 2 title 'estimated f_"
         << axis[k] << "', " << data << " using 1:" << r.bullet_force + k + 1 << " with lines dt 2 title 'Bullet f_"
         << axis[k] << "'";
    gp << "\n";
  }
  // 6b'. Several estimated contacts: |f| estimated vs Bullet, one panel each.
  if (!r.estimated_forces.empty()) {
    output("wrench_estimation.png");
    const int n = static_cast<int>(r.estimated_forces.size());
    gp << "set multiplot layout " << n << ",1 title 'contact forces |f|: estimated from the F/T sensors vs Bullet'\n"
       << "set ylabel 'N'\n";
    for (int i = 0; i < n; ++i) {
      const int e = r.estimated_forces[i] + 1, b = r.bullet_forces[i] + 1;
      std::string name = log.columnName(r.estimated_forces[i]);
      name = name.substr(16, name.size() - 18);  // estimated_force_<frame>_x
      gp << "set title " << quoted(name) << "\nplot " << data << " using 1:(sqrt($" << e << "**2+$" << e + 1 << "**2+$"
         << e + 2 << "**2)) with lines lw 2 title 'estimated', " << data << " using 1:(sqrt($" << b << "**2+$" << b + 1
         << "**2+$" << b + 2 << "**2)) with lines dt 2 title 'Bullet'\n";
    }
    gp << "unset multiplot\nunset title\n";
  }
  // 6b''. Arm force regulation.
  if (!r.arm_forces.empty()) {
    output("arm_forces.png");
    gp << "set title 'arm contact forces (Bullet, normal) and set values'\nset ylabel 'N'\nplot ";
    for (std::size_t i = 0; i < r.arm_forces.size(); ++i)
      gp << (i ? ", " : "") << series(data, log, {r.arm_forces[i]}) << ", " << r.arm_force_values[i]
         << " with lines dt 2 notitle";
    gp << "\n";
  }
  // 6c. Force tasks: alphas of their pairs, measured force against its reference.
  if (!r.task_forces.empty()) {
    output("force_tasks.png");
    gp << "set multiplot layout 2,1 title 'force tasks'\nset title '" << r.force_alphas_title << "'\n"
       << "set xlabel ''\nset ylabel 'alpha'\nset yrange [-0.05:1.05]\n";
    if (!r.force_alphas.empty())
      gp << "plot " << series(data, log, r.force_alphas) << "\n";
    else
      gp << "set label 1 '" << (r.ghc ? "no alpha changes" : "no alphas (not a GHC solver)")
         << "' at graph 0.5,0.5 center\nplot NaN notitle\nunset label 1\n";
    gp << "unset yrange\nset title 'measured force (low-passed) and reference'\nset ylabel 'N'\nset xlabel 'time (s)'\nplot "
       << series(data, log, r.task_forces);
    for (const int c : r.task_force_references)
      gp << ", " << data << " using 1:" << c + 1 << " with lines dt 2 title " << quoted(title(log, c));
    gp << "\nunset multiplot\n";
  }
  gp << "set title ''\n";
  // 7. Integrated |jerk|.
  if (r.jerk_integral >= 0) {
    output("jerk.png");
    gp << "set title 'integrated |jerk|'\nset ylabel 'rad/s^2'\nplot " << data << " using 1:" << r.jerk_integral + 1
       << " with lines title 'int sum |dddq| dt'\n";
  }
  // 8. Balancing: CoM, torque norm, feet.
  if (r.com_y >= 0) {
    output("com.png");
    gp << "set title 'CoM y'\nset ylabel 'm'\nplot " << data << " using 1:" << r.com_ref_y + 1
       << " with lines dt 2 title 'reference', " << data << " using 1:" << r.com_y + 1 << " with lines title 'CoM'\n";
    output("torque_norm.png");
    gp << "set title 'torque norm'\nset ylabel 'N m'\nplot " << series(data, log, {r.tau_norm}) << "\n";
    output("feet.png");
    gp << "set title ''\nset multiplot layout 2,1 title 'feet'\nset ylabel 'CoP y, sole frame (m)'\nset xlabel ''\nplot "
       << series(data, log, r.cop_y) << "\nset ylabel 'M_x (N m)'\nset xlabel 'time (s)'\nplot "
       << series(data, log, r.moment_x) << "\nunset multiplot\n";
  }
  gp << "unset output\n";
  const std::string script = (dir / "plots.gp").string();
  std::ofstream(script) << gp.str();
  const std::string command = "gnuplot " + quoted(script) + " > " + quoted((dir / "plots.log").string()) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    result.warning = "gnuplot failed (see " + (dir / "plots.log").string() + "): some plots may be missing";
  }
  return result;
}

}  // namespace hierarch::sandbox
