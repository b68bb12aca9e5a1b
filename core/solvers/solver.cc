#include "core/solvers/solver.h"

#include "core/expects.h"
#include "core/solvers/solver_dls.h"
#include "core/solvers/solver_inverse.h"
#include "core/solvers/solver_pinv.h"
#include "core/solvers/solver_sdls.h"
#include "core/solvers/solver_transpose.h"

namespace vmsim {

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Ok: return "ok";
    case SolveStatus::Degraded: return "degraded";
    case SolveStatus::Failed: return "failed";
  }
  return "unknown";
}

std::unique_ptr<VelocitySolver> makeSolver(SolverMethod method, const SolverOptions& o) {
  switch (method) {
    case SolverMethod::Inverse: return std::make_unique<InverseSolver>(o);
    case SolverMethod::Pinv: return std::make_unique<PinvSolver>(o);
    case SolverMethod::Transpose: return std::make_unique<TransposeSolver>(o);
    case SolverMethod::Dls: return std::make_unique<DlsSolver>(o, false);
    case SolverMethod::Wdls: return std::make_unique<DlsSolver>(o, true);
    case SolverMethod::Sdls: return std::make_unique<SdlsSolver>(o);
  }
  VMSIM_EXPECTS(false, "a solver method of the name table");
}

}  // namespace vmsim
