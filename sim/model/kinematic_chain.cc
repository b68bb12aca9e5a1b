#include "sim/model/kinematic_chain.h"

#include <algorithm>
#include <stdexcept>

namespace vmsim {

std::vector<int> chainJoints(const mjModel* m, int root_body, int tip_body) {
  std::vector<int> bodies;  // tip first
  int b = tip_body;
  while (b != root_body) {
    if (b <= 0) {
      throw std::invalid_argument("body '" + bodyName(m, tip_body) + "' is not carried by body '" +
                                  bodyName(m, root_body) + "'");
    }
    bodies.push_back(b);
    b = m->body_parentid[b];
  }
  std::vector<int> joints;
  for (auto it = bodies.rbegin(); it != bodies.rend(); ++it) {
    for (int k = 0; k < m->body_jntnum[*it]; ++k) {
      const int j = m->body_jntadr[*it] + k;
      if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) joints.push_back(j);
    }
  }
  return joints;
}

std::vector<int> jointsOffChain(const mjModel* m, const std::vector<int>& chain, const std::vector<int>& excluded) {
  std::vector<int> out;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) continue;
    if (std::find(chain.begin(), chain.end(), j) != chain.end()) continue;
    if (std::find(excluded.begin(), excluded.end(), j) != excluded.end()) continue;
    out.push_back(j);
  }
  return out;
}

std::string jointName(const mjModel* m, int j) {
  const char* n = mj_id2name(m, mjOBJ_JOINT, j);
  return n && *n ? n : "joint" + std::to_string(j);
}

std::string bodyName(const mjModel* m, int b) {
  if (b == 0) return "world";
  const char* n = mj_id2name(m, mjOBJ_BODY, b);
  return n && *n ? n : "body" + std::to_string(b);
}

std::string actuatorName(const mjModel* m, int a) {
  const char* n = mj_id2name(m, mjOBJ_ACTUATOR, a);
  return n && *n ? n : "actuator" + std::to_string(a);
}

std::string jointList(const mjModel* m, const std::vector<int>& joints) {
  std::string s;
  for (int j : joints) s += (s.empty() ? "" : ", ") + jointName(m, j);
  return s.empty() ? "(none)" : s;
}

}  // namespace vmsim
