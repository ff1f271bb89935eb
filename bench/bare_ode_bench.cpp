// Bare ODE: the same chains with dWorldStep and no drag, motors or checks, as the floor
// the water world is measured against.   build/release/bare_ode_bench
#include <benchmark/benchmark.h>
#include <ode/ode.h>

#include "sim/ode_context.h"

namespace {

void BM_BareOdeChain(benchmark::State& state) {
  evo::ensure_ode_thread();
  const int n = int(state.range(0));
  dWorldID w = dWorldCreate();
  dWorldSetGravity(w, 0, 0, 0);
  dBodyID prev = nullptr;
  for (int i = 0; i < n; ++i) {
    dBodyID b = dBodyCreate(w);
    dMass m;
    dMassSetCapsule(&m, 1000, 3, 0.12, 0.4);
    dBodySetMass(b, &m);
    dBodySetPosition(b, 0, 0, 0.4 * i);
    if (prev) {
      dJointID j = dJointCreateHinge(w, nullptr);
      dJointAttach(j, prev, b);
      dJointSetHingeAnchor(j, 0, 0, 0.4 * i - 0.2);
      dJointSetHingeAxis(j, 1, 0, 0);
      dJointSetHingeParam(j, dParamLoStop, -0.7);
      dJointSetHingeParam(j, dParamHiStop, 0.7);
      dJointSetHingeParam(j, dParamFMax, 500);
      dJointSetHingeParam(j, dParamVel, (i % 2) ? 2.0 : -2.0);
    }
    prev = b;
  }
  for (auto _ : state) dWorldStep(w, 0.01);
  state.SetItemsProcessed(state.iterations());
  dWorldDestroy(w);
}
BENCHMARK(BM_BareOdeChain)->Arg(3)->Arg(6)->Arg(10)->MinTime(1.0);

}  // namespace

BENCHMARK_MAIN();
