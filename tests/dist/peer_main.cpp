// A worker that is another program than evoquarium (another build, as far as the identity
// check can tell): `mpirun -np 1 evoquarium ... : -np 1 evq_dist_peer` must stop at the check.
#include <cstdio>

#include "dist/job_kinds.h"
#include "dist/mpi_session.h"

int main(int argc, char** argv) {
  evo::dist::MpiSession session(&argc, &argv);
  if (!session.startup_error().empty()) return session.finish(1);
  if (session.is_worker()) return session.serve(evo::dist::standard_job_kinds());
  std::fprintf(stderr, "evq_dist_peer: only a worker\n");
  return session.finish(1);
}
