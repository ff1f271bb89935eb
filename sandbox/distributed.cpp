#include "distributed.h"

#include "commands.h"

#if EVQ_HAVE_MPI
#include "dist/follow_job.h"
#include "dist/mpi_session.h"
#include "dist/swim_job.h"
#include "dist/task_farm.h"
#endif

namespace evo::cli {

namespace {
dist::MpiSession* session = nullptr;
}

void set_mpi_session(dist::MpiSession* s) { session = s; }

#if EVQ_HAVE_MPI
int mpi_ranks() { return session ? session->size() : 1; }
#else
int mpi_ranks() { return 1; }
#endif

void add_mpi_timeout_option(CLI::App* app, double& seconds) {
#if !EVQ_HAVE_MPI
  (void)app, (void)seconds;  // a build without MPI has no workers to wait for
#else
  app->add_option("--mpi-timeout", seconds,
                  "Under mpirun: end the run when a worker holding work sends nothing for this many\n"
                  "seconds (busy workers send a heartbeat every 0.5 s; default 30)")
      ->check(finite_range(1.0, 86400.0));
#endif
}

std::unique_ptr<Evaluator> make_swim_evaluator(int threads, double mpi_timeout) {
#if EVQ_HAVE_MPI
  if (mpi_ranks() > 1) return std::make_unique<dist::MpiEvaluator>(session->farm(threads, mpi_timeout));
#endif
  (void)mpi_timeout;
  return std::make_unique<ThreadEvaluator>(threads);
}

std::unique_ptr<BrainEvaluator> make_brain_evaluator(int threads, double mpi_timeout, const Creature& creature,
                                                     const Path& path) {
#if EVQ_HAVE_MPI
  if (mpi_ranks() > 1)
    return std::make_unique<dist::MpiBrainEvaluator>(session->farm(threads, mpi_timeout), creature, path);
#endif
  (void)threads, (void)mpi_timeout, (void)creature, (void)path;
  return nullptr;
}

}  // namespace evo::cli
