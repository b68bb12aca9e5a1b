#include "sim/drives/mass_matrix_rows.h"

#include <stdexcept>
#include <string>

namespace vmsim {

MassMatrixRows::MassMatrixRows(const mjModel* m, const std::vector<int>& dofs) {
  for (int i : dofs) {
    if (i < 0 || i >= m->nv)
      throw std::invalid_argument("MassMatrixRows: DOF " + std::to_string(i) + " of " + std::to_string(m->nv));
    row_start_.push_back(static_cast<int>(terms_.size()));
    terms_.push_back({m->dof_Madr[i], i});  // M_ii
    // the ancestors j of i: M_ij at dof_Madr[i] + 1, + 2, ... (parent first)
    int adr = m->dof_Madr[i] + 1;
    for (int j = m->dof_parentid[i]; j >= 0; j = m->dof_parentid[j]) terms_.push_back({adr++, j});
    // the descendants k of i: M_ki = M_ik in row k's ancestor list
    for (int k = i + 1; k < m->nv; ++k) {
      int kadr = m->dof_Madr[k] + 1;
      for (int j = m->dof_parentid[k]; j >= 0; j = m->dof_parentid[j], ++kadr) {
        if (j == i) {
          terms_.push_back({kadr, k});
          break;
        }
      }
    }
  }
  row_start_.push_back(static_cast<int>(terms_.size()));
}

void MassMatrixRows::multiply(const mjData* d, const mjtNum* v, mjtNum* out) const {
  for (size_t r = 0; r + 1 < row_start_.size(); ++r) {
    mjtNum s = 0;
    for (int t = row_start_[r]; t < row_start_[r + 1]; ++t) s += d->qM[terms_[t].madr] * v[terms_[t].dof];
    out[r] = s;
  }
}

}  // namespace vmsim
