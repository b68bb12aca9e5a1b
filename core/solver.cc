#include "core/solver.h"

#include <stdexcept>

#include "core/solver_dls.h"
#include "core/solver_inverse.h"
#include "core/solver_pinv.h"
#include "core/solver_transpose.h"

namespace vmsim {

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Ok: return "ok";
    case SolveStatus::Degraded: return "degraded";
    case SolveStatus::Failed: return "failed";
  }
  return "unknown";
}

const char* solverMethodList() { return "inverse, pinv, transpose, dls, wdls"; }

bool isSolverMethod(const std::string& m) {
  return m == "inverse" || m == "pinv" || m == "transpose" || m == "dls" || m == "wdls";
}

std::unique_ptr<VelocitySolver> makeSolver(const std::string& method, const SolverOptions& o) {
  if (method == "inverse") return std::make_unique<InverseSolver>(o);
  if (method == "pinv") return std::make_unique<PinvSolver>(o);
  if (method == "transpose") return std::make_unique<TransposeSolver>(o);
  if (method == "dls") return std::make_unique<DlsSolver>(o, false);
  if (method == "wdls") return std::make_unique<DlsSolver>(o, true);
  throw std::invalid_argument("unknown solver method '" + method + "'; methods are: " +
                              solverMethodList());
}

void computeSingularValues(const Eigen::MatrixXd& J, Eigen::JacobiSVD<Eigen::MatrixXd>* svd,
                           SolveResult* out, bool with_uv) {
  svd->compute(J, with_uv ? (Eigen::ComputeThinU | Eigen::ComputeThinV) : 0);
  out->singular_values = svd->singularValues();
}

}  // namespace vmsim
