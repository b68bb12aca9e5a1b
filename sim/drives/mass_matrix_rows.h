// Chosen rows of M(q) v, summed term by term in the order MuJoCo 2.2.2's mj_mulM sums them,
// so that each row is bit for bit the one mj_mulM gives (tests/sim/drives/mass_matrix_rows_test.cc
// checks it against mj_mulM). A drive that needs only its own DOFs' rows of M acc (the arm's,
// the vehicle's free joint) computes those, instead of all nv rows with mj_mulM.
// mj_mulM (2.2.2) for row i: res_i = 0 + M_ii v_i (a simple DOF: M_ii v_i), then M_ij v_j for
// the ancestors j of i (parent first), then M_ki v_k for the descendants k of i in increasing k.
// M is d->qM (MuJoCo's sparse lower triangle, dof_Madr / dof_parentid), set by mj_step1.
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
  struct Row {
    Term diagonal;
    bool simple;              // dof_simplenum != 0: mj_mulM stores M_ii v_i without adding
    int first, end;           // its off-diagonal terms: terms_[first, end)
  };
  std::vector<Row> rows_;
  std::vector<Term> terms_;
};

}  // namespace vmsim
