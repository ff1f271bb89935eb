#pragma once
// Messages between ranks over MPI_COMM_WORLD, never blocking: sends are MPI_Isend whose
// buffers are kept until MPI says they are done, receives are an MPI_Iprobe for whatever has
// arrived. A rank that blocked in MPI (Open MPI spins while it waits) would take a core from
// the evaluation threads, and could not notice a worker that stopped answering.
#include <cstdint>
#include <list>
#include <string>

#include <mpi.h>

namespace evo::dist {

// Message tags and what follows in the bytes (dist/wire.h).
enum Tag : int {
  kSetup = 1,  // rank 0 -> worker: int threads
  kHello,      // worker -> rank 0: int threads, text host
  kContext,    // rank 0 -> worker: u64 job, text kind, text context
  kTask,       // rank 0 -> worker: u64 job, u64 index, text item
  kResult,     // worker -> rank 0: u64 job, u64 index, text result
  kFailure,    // worker -> rank 0: u64 job, u64 index, text what went wrong
  kBeat,       // worker -> rank 0: still working (sent while it holds tasks)
  kStop,       // rank 0 -> worker
};

struct Message {
  int source = -1;
  int tag = 0;
  std::string bytes;
};

class Transport {
 public:
  ~Transport();
  void send(int dest, int tag, std::string bytes);
  // Moves sends along; true when none is pending.
  bool progress();
  // Waits (polling) until every send is done or `seconds` have passed; true if all are done.
  bool drain(double seconds);
  // A message that has arrived from `source` (-1: any rank), if any.
  bool receive(Message* m, int source = -1);
  // Forgets pending sends without waiting (before MPI_Abort).
  void abandon();

 private:
  struct Pending {
    std::string bytes;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  std::list<Pending> pending_;
};

// Throws std::runtime_error("MPI: <what>: <Open MPI's message>") if `rc` is not MPI_SUCCESS,
// and remembers it: after a failed MPI call the job cannot be ended in order (mpi_failed()).
void check_mpi(int rc, const char* what);
bool mpi_failed();

}  // namespace evo::dist
