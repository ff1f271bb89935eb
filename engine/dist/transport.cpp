#include "dist/transport.h"

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace evo::dist {

namespace {
std::atomic<bool> failed{false};
}  // namespace

bool mpi_failed() { return failed; }

void check_mpi(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  failed = true;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string("MPI: ") + what + ": " + std::string(text, size_t(len)));
}

Transport::~Transport() { abandon(); }

void Transport::send(int dest, int tag, std::string bytes) {
  pending_.push_back(Pending{std::move(bytes)});
  Pending& p = pending_.back();
  check_mpi(MPI_Isend(p.bytes.data(), int(p.bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &p.request), "sending");
}

bool Transport::progress() {
  for (auto it = pending_.begin(); it != pending_.end();) {
    int done = 0;
    check_mpi(MPI_Test(&it->request, &done, MPI_STATUS_IGNORE), "sending");
    it = done ? pending_.erase(it) : std::next(it);
  }
  return pending_.empty();
}

bool Transport::drain(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!progress()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return true;
}

bool Transport::receive(Message* m, int source) {
  int flag = 0;
  MPI_Status status;
  check_mpi(MPI_Iprobe(source < 0 ? MPI_ANY_SOURCE : source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status),
            "probing for messages");
  if (!flag) return false;
  int count = 0;
  check_mpi(MPI_Get_count(&status, MPI_BYTE, &count), "sizing a message");
  m->source = status.MPI_SOURCE;
  m->tag = status.MPI_TAG;
  m->bytes.assign(size_t(count), '\0');
  check_mpi(
      MPI_Recv(m->bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
      "receiving");
  return true;
}

void Transport::abandon() { pending_.clear(); }

}  // namespace evo::dist
