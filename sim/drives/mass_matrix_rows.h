// Chosen rows of M(q) v, for a drive that needs only its own DOFs' rows of M acc (the arm's,
// the vehicle's free joint) instead of all nv rows from mj_mulM. Row i of M v is the sum of
// M_ij v_j over the DOFs j on i's branch of the kinematic tree (i itself, its ancestors and
// its descendants): M's other entries are structurally zero. M is d->qM, MuJoCo's sparse
// lower triangle (dof_Madr, dof_parentid), set by mj_step1. Agrees with mj_mulM to rounding
// (tests/sim/drives/mass_matrix_rows_test.cc).
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

namespace vmsim {

class MassMatrixRows {
 public:
  // dofs: the rows wanted, each in [0, nv).
  MassMatrixRows(const mjModel* m, const std::vector<int>& dofs);
  // out[r] = (M v)[dofs[r]]; v has nv entries, out dofs.size().
  void multiply(const mjData* d, const mjtNum* v, mjtNum* out) const;

 private:
  struct Term {
    int madr;  // index into d->qM
    int dof;   // index into v
  };
  std::vector<int> row_start_;  // row r's terms: terms_[row_start_[r], row_start_[r + 1])
  std::vector<Term> terms_;
};

}  // namespace vmsim
