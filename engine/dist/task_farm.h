#pragma once
// Rank 0's side of a job: its items go out one at a time to whichever rank has a free
// evaluation thread (rank 0's own threads included), so a slow body holds up one thread, not
// a batch; results are stored by index, so the outcome does not depend on who ran what.
//
// Faults: a worker that holds items and sends nothing (no result, no heartbeat: a busy worker
// sends one every 0.5 s from a thread that does not evaluate) for `timeout` seconds is lost:
// run() throws WorkerLost naming the rank, and the session then aborts the job
// (MpiSession::finish). A worker process that dies is noticed first by Open MPI's mpirun,
// which ends the job itself and names the rank.
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dist/eval_threads.h"

namespace evo::dist {

class MpiSession;

struct WorkerLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct FarmJob {
  std::string kind;     // JobKinds name the workers evaluate with
  std::string context;  // sent to every worker once per job
  size_t count = 0;
  std::function<std::string(size_t)> encode_item;     // item i for a worker
  std::function<std::string(size_t)> evaluate_local;  // result bytes of item i, on rank 0's threads
};

class TaskFarm {
 public:
  TaskFarm(MpiSession& session, int threads, double timeout_s);
  // Results of items 0..count-1, in order. `on_progress(done)` on this thread after each.
  std::vector<std::string> run(const FarmJob& job, const std::function<void(size_t done)>& on_progress = {});

  int concurrency() const;  // evaluation threads over all ranks
  bool lost() const { return lost_; }

 private:
  struct Worker {
    int rank = 0;
    int capacity = 0;  // its threads
    std::string host;
    int in_flight = 0;
    double last_heard = 0.0;  // s on this rank's clock
  };
  [[noreturn]] void lose(const Worker& w, const std::string& why);
  Worker& worker(int rank);

  MpiSession& session_;
  double timeout_;
  EvalThreads local_;
  std::vector<Worker> workers_;
  uint64_t job_ = 0;
  bool lost_ = false;
};

}  // namespace evo::dist
