#pragma once
// How evolve and train evaluate: on this machine's threads, or, when the process is rank 0
// of an MPI job of several ranks (mpirun -np N evoquarium ...), on every rank's threads
// (engine/dist). A build without MPI (EVQ_MPI=OFF) always uses threads.
#include <memory>

#include <CLI/CLI.hpp>

#include "brain/brain_evaluator.h"
#include "brain/path.h"
#include "evolve/evaluator.h"
#include "genome/creature.h"

namespace evo::dist {
class MpiSession;
}

namespace evo::cli {

// Set by main for rank 0 of an MPI job; null otherwise.
void set_mpi_session(dist::MpiSession* session);
int mpi_ranks();  // ranks in the job (1 without one)

// How long a worker holding work may stay silent before the run ends (--mpi-timeout).
inline constexpr double kDefaultMpiTimeout = 30.0;
void add_mpi_timeout_option(CLI::App* app, double& seconds);

std::unique_ptr<Evaluator> make_swim_evaluator(int threads, double mpi_timeout);
// Null when the run has no other ranks: run_training then uses its own threads.
std::unique_ptr<BrainEvaluator> make_brain_evaluator(int threads, double mpi_timeout, const Creature& creature,
                                                     const Path& path);

}  // namespace evo::cli
