// vmsim_bare_load MODEL.xml: the baseline of vmsim's start-up figure (vmsim bench --all): a
// bare C++ program that loads a model with MuJoCo (mj_loadXML + mj_makeData) and exits, so
// that `vmsim check`'s fresh process is compared with a fresh process doing only the load.
#include <cstdio>

#include <mujoco/mujoco.h>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: vmsim_bare_load MODEL.xml\n");
    return 2;
  }
  char error[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, error, sizeof error);
  if (!m) {
    std::fprintf(stderr, "vmsim_bare_load: %s: %s\n", argv[1], error);
    return 2;
  }
  mjData* d = mj_makeData(m);
  mj_deleteData(d);
  mj_deleteModel(m);
  return 0;
}
