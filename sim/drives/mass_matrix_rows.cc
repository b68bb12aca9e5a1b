#include "sim/drives/mass_matrix_rows.h"

#include <stdexcept>
#include <string>

namespace vmsim {

MassMatrixRows::MassMatrixRows(const mjModel* m, const std::vector<int>& dofs) {
  rows_.reserve(dofs.size());
  for (int i : dofs) {
    if (i < 0 || i >= m->nv) throw std::invalid_argument("MassMatrixRows: DOF " + std::to_string(i) + " of " + std::to_string(m->nv));
    Row row;
    row.diagonal = {m->dof_Madr[i], i};
    row.simple = m->dof_simplenum[i] != 0;
    row.first = static_cast<int>(terms_.size());
    // the ancestors of i, parent first: M_ij at dof_Madr[i] + 1, + 2, ...
    if (!row.simple) {
      int adr = m->dof_Madr[i] + 1;
      for (int j = m->dof_parentid[i]; j >= 0; j = m->dof_parentid[j]) terms_.push_back({adr++, j});
    }
    // the descendants k > i (increasing k), where i is on k's chain of ancestors
    for (int k = i + 1; k < m->nv; ++k) {
      if (m->dof_simplenum[k] != 0) continue;  // mj_mulM adds nothing from a simple DOF's row
      int adr = m->dof_Madr[k] + 1;
      for (int j = m->dof_parentid[k]; j >= 0; j = m->dof_parentid[j], ++adr) {
        if (j == i) {
          terms_.push_back({adr, k});
          break;
        }
      }
    }
    row.end = static_cast<int>(terms_.size());
    rows_.push_back(row);
  }
}

void MassMatrixRows::multiply(const mjData* d, const mjtNum* v, mjtNum* out) const {
  const mjtNum* qM = d->qM;
  for (size_t r = 0; r < rows_.size(); ++r) {
    const Row& row = rows_[r];
    const mjtNum diagonal = qM[row.diagonal.madr] * v[row.diagonal.dof];
    mjtNum s = row.simple ? diagonal : diagonal + 0.0;  // mj_mulM adds to its zeroed res_i
    for (int t = row.first; t < row.end; ++t) s = qM[terms_[t].madr] * v[terms_[t].dof] + s;
    out[r] = s;
  }
}

}  // namespace vmsim
