#include "app/run_report.h"

#include <cmath>
#include <iomanip>

#include "core/io/number_format.h"

namespace vmsim::app {

void printWarnings(std::ostream& out, const std::vector<RunWarning>& warnings) {
  if (warnings.empty()) return;
  out << "  warnings      " << warnings.size() << " (also in summary.json \"warnings\"; docs/reliability.md)\n";
  for (const RunWarning& w : warnings) out << "    " << w.kind << ": " << w.message << "\n";
}

void printRunReport(std::ostream& out, const Config& c, const RunResult& r, const std::string& out_dir) {
  const TrackingSummary& m = r.metrics;
  out << std::fixed;
  out << "vmsim: " << c.source << "  [" << toString(c.sim.mode) << ", " << toString(c.task) << " task, "
      << toString(c.controller.method) << ", K=";
  for (size_t i = 0; i < c.controller.gain.size(); ++i)
    out << (i ? "/" : "") << std::setprecision(3) << c.controller.gain[i];
  out << (c.controller.open_loop     ? ", open loop"
          : c.controller.feedforward ? ", feedforward"
                                     : ", no feedforward")
      << "]\n";
  out << "  dofs          ";
  for (size_t i = 0; i < r.dof_names.size(); ++i) out << (i ? ", " : "") << r.dof_names[i];
  out << "  (end effector: " << r.model.end_effector << ")\n";
  if (!r.model.uncontrolled.empty()) {
    out << "  not controlled";
    for (size_t i = 0; i < r.model.uncontrolled.size(); ++i) out << (i ? ", " : " ") << r.model.uncontrolled[i];
    out << "  (off the chain to the end effector; model.joints overrides)\n";
  }
  if (!r.model.keyframe.empty())
    out << "  initial state keyframe '" << r.model.keyframe << "' (" << r.model.keyframe_source << ")\n";
  if (r.model.dynamic) {
    out << "  drive         " << r.model.drive_used << " (low_level.drive: " << r.model.drive_requested << ")";
    if (r.model.drive_used == "actuators")
      out << ", the model's own actuators";
    else
      out << ", vmsim's joint torque loop";
    out << "\n";
  }
  out << "  status        " << toString(r.status) << (r.reason.empty() ? "" : ": " + r.reason) << "\n";
  out << std::setprecision(6);
  out << "  position err  rms " << m.rms_position_error << " m, max " << m.max_position_error << " m, final "
      << m.final_position_error << " m\n";
  out << "  settle time   ";
  if (std::isnan(m.settle_time))
    out << "not settled (threshold " << std::setprecision(4) << c.settle_threshold << " m)\n";
  else if (m.settle_time == 0.0)
    out << "0 s: below the threshold (" << std::setprecision(4) << c.settle_threshold << " m) from the first tick on\n";
  else
    out << std::setprecision(3) << m.settle_time << " s (threshold " << std::setprecision(4) << c.settle_threshold
        << " m)\n";
  out << std::setprecision(4);
  out << "  peak speed    " << m.peak_speed << "   min sigma_min " << m.min_sigma_min << "   saturated ticks "
      << m.saturated_ticks << "   degraded ticks " << m.degraded_ticks << "\n";
  for (const RunResult::Clearance& x : r.clearances)
    out << "  clearance     " << x.task << ": min " << x.min_distance << " m (bound " << x.bound << " m)\n";
  if (!r.clearances.empty()) out << "  clearance guard acted on " << r.clearance_guard_ticks << " ticks\n";
  printWarnings(out, r.warnings);
  out << "  " << m.ticks << " control ticks, " << r.physics_steps << " physics steps, " << std::setprecision(2)
      << r.sim_time << " s simulated in " << std::setprecision(3) << r.wall_time << " s\n";
  if (!out_dir.empty()) out << "  wrote " << out_dir << "/log.csv, summary.json, config.effective.yaml\n";
}

void printRenderReport(std::ostream& out, long frames, double fps, FrameSize size, const std::string& written,
                       const std::string& plots) {
  out << "frames        " << frames << " at " << formatNumber(fps) << " fps, " << size.width << "x" << size.height
      << " -> " << written << "\n";
  if (!plots.empty()) out << "plots         " << plots << "\n";
}

}  // namespace vmsim::app
