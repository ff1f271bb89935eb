#include "dist/mpi_session.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <mpi.h>

#include "dist/build_identity.h"
#include "dist/task_farm.h"

namespace evo::dist {

namespace {
constexpr int kIdentityBytes = 4096;  // a rank's identity and host name, NUL-padded
constexpr int kVerdictBytes = 1024;
constexpr double kStopSeconds = 10.0;  // for the stop messages to leave before finalising
}  // namespace

bool launched_by_mpi() { return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK"); }

MpiSession::MpiSession(int* argc, char*** argv) {
  int provided = 0;
  // Only the thread that called MPI_Init calls MPI; evaluation threads never do.
  if (MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init_thread failed");
  // Errors come back as codes (check_mpi) instead of ending every rank at once.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  char name[MPI_MAX_PROCESSOR_NAME];
  int len = 0;
  MPI_Get_processor_name(name, &len);
  host_.assign(name, size_t(len));
  check_identities();
}

MpiSession::~MpiSession() {
  if (!finished_) finish(1);
}

void MpiSession::check_identities() {
  std::string mine = this_build().encode() + "host=" + host_ + "\n";
  mine.resize(kIdentityBytes, '\0');
  std::vector<char> all(rank_ == 0 ? size_t(kIdentityBytes) * size_t(size_) : 0);
  check_mpi(MPI_Gather(mine.data(), kIdentityBytes, MPI_CHAR, all.data(), kIdentityBytes, MPI_CHAR, 0, MPI_COMM_WORLD),
            "gathering build identities");
  std::string verdict(kVerdictBytes, '\0');
  if (rank_ == 0) {
    // Each rank's identity, and its host apart (hosts differ, builds must not).
    auto split = [](const char* text, std::string* host) {
      BuildIdentity id = BuildIdentity::decode(text);
      for (const auto& [k, v] : id.fields)
        if (k == "host") *host = v;
      std::erase_if(id.fields, [](const auto& f) { return f.first == "host"; });
      return id;
    };
    std::string host;
    const BuildIdentity here = split(mine.c_str(), &host);
    for (int r = 1; r < size_; ++r) {
      const BuildIdentity there = split(all.data() + size_t(r) * kIdentityBytes, &host);
      const std::string diff = identity_difference(here, there);
      if (diff.empty()) continue;
      const std::string message = "rank " + std::to_string(r) + " on " + host + " runs another build than rank 0 on " +
                                  host_ + ": " + diff + " (every host needs the same evoquarium and libraries)";
      std::strncpy(verdict.data(), message.c_str(), kVerdictBytes - 1);
      break;
    }
  }
  check_mpi(MPI_Bcast(verdict.data(), kVerdictBytes, MPI_CHAR, 0, MPI_COMM_WORLD), "sharing the build check");
  startup_error_ = verdict.c_str();
}

TaskFarm& MpiSession::farm(int threads, double timeout_s) {
  if (!farm_) farm_ = std::make_unique<TaskFarm>(*this, threads, timeout_s);
  return *farm_;
}

int MpiSession::finish(int code) {
  if (finished_) return code;
  finished_ = true;
  const bool lost = (farm_ && farm_->lost()) || mpi_failed();
  if (rank_ == 0 && startup_error_.empty()) {
    bool stopped = !lost;
    if (stopped) {
      try {
        for (int r = 1; r < size_; ++r) transport_.send(r, kStop, "");
        stopped = transport_.drain(kStopSeconds);
      } catch (const std::exception&) {
        stopped = false;
      }
    }
    if (!stopped) {
      // A lost worker may never reach MPI_Finalize, and Open MPI's would wait for it.
      std::fflush(stdout);
      std::fflush(stderr);
      MPI_Abort(MPI_COMM_WORLD, code != 0 ? code : 1);
    }
  } else if (rank_ != 0) {
    transport_.drain(kStopSeconds);
  }
  MPI_Finalize();
  return code;
}

}  // namespace evo::dist
