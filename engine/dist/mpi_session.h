#pragma once
// A process's part in an MPI job (Open MPI): rank 0 runs the command (the genetic algorithm,
// every file, the progress bar) and farms evaluations out (dist/task_farm.h); every other rank
// is a worker that evaluates what it is sent (dist/worker.h) until rank 0 says stop.
//
// MPI is started only when a launcher started the process: Open MPI's mpirun sets
// OMPI_COMM_WORLD_SIZE in every rank's environment, PMIx launchers (srun --mpi=pmix) set
// PMIX_RANK. Without one the program never touches MPI and behaves as a build without it:
// MPI_Init on its own (a "singleton") would start Open MPI's runtime for a job of one, which
// costs time at every start and fails where it cannot open its sockets.
//
// At start the ranks compare build identities (dist/build_identity.h); a mismatch is reported
// by rank 0 in one line before any work.
#include <memory>
#include <string>

#include "dist/transport.h"

namespace evo::dist {

class TaskFarm;
struct JobKinds;

bool launched_by_mpi();

class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);  // MPI_Init_thread and the identity check
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_worker() const { return rank_ != 0; }
  const std::string& host() const { return host_; }
  // Not empty when the ranks run different builds; rank 0 has the message naming the rank.
  const std::string& startup_error() const { return startup_error_; }

  // Workers: evaluates jobs until rank 0 says stop; then finish(0).
  int serve(const JobKinds& kinds);

  // Rank 0: the farm over every rank, made on first use with `threads` evaluation threads on
  // each rank (0: every core of that host) and `timeout_s` as the longest a busy worker may
  // stay silent (dist/task_farm.h).
  TaskFarm& farm(int threads, double timeout_s);

  // Ends the process's part in the job and returns `code`: rank 0 tells the workers to stop,
  // then everyone finalises. After a worker was lost (it may hang any collective step) rank 0
  // aborts the whole job with `code` instead, which Open MPI's mpirun returns.
  int finish(int code);

  Transport& transport() { return transport_; }

 private:
  void check_identities();

  int rank_ = 0, size_ = 1;
  std::string host_;
  std::string startup_error_;
  Transport transport_;
  std::unique_ptr<TaskFarm> farm_;
  bool finished_ = false;
};

}  // namespace evo::dist
