#include "dist/task_farm.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>

#include "dist/mpi_session.h"
#include "dist/wire.h"

namespace evo::dist {

namespace {
constexpr double kPollSeconds = 0.0005;  // the loop's period when nothing happens

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

TaskFarm::TaskFarm(MpiSession& session, int threads, double timeout_s)
    : session_(session), timeout_(timeout_s), local_(threads) {
  Transport& t = session_.transport();
  for (int r = 1; r < session_.size(); ++r) {
    t.send(r, kSetup, WireWriter().pod(threads).take());
    Worker w;
    w.rank = r;
    w.host = "?";
    w.last_heard = now_s();
    workers_.push_back(w);
  }
  // Every worker says how many threads it has before any work goes out.
  size_t heard = 0;
  while (heard < workers_.size()) {
    Message m;
    bool any = false;
    while (t.receive(&m)) {
      any = true;
      if (m.tag != kHello || m.source < 1 || m.source >= session_.size()) continue;
      WireReader in(m.bytes);
      Worker& w = worker(m.source);
      if (w.capacity == 0) ++heard;
      w.capacity = in.pod<int>();
      w.host = in.text();
    }
    t.progress();
    for (const Worker& w : workers_)
      if (w.capacity == 0 && now_s() - w.last_heard > timeout_)
        lose(w, "has not answered rank 0 for " + std::to_string(int(timeout_)) + " s (--mpi-timeout)");
    if (!any) std::this_thread::sleep_for(std::chrono::duration<double>(kPollSeconds));
  }
}

TaskFarm::Worker& TaskFarm::worker(int rank) { return workers_[size_t(rank - 1)]; }

int TaskFarm::concurrency() const {
  int n = local_.size();
  for (const Worker& w : workers_) n += w.capacity;
  return n;
}

void TaskFarm::lose(const Worker& w, const std::string& why) {
  lost_ = true;
  throw WorkerLost("worker rank " + std::to_string(w.rank) + " on " + w.host + " " + why);
}

std::vector<std::string> TaskFarm::run(const FarmJob& job, const std::function<void(size_t)>& on_progress) {
  Transport& t = session_.transport();
  const uint64_t id = ++job_;
  const size_t n = job.count;
  std::vector<std::string> results(n);
  if (n == 0) return results;
  for (Worker& w : workers_) {
    t.send(w.rank, kContext, WireWriter().pod(id).text(job.kind).text(job.context).take());
    w.in_flight = 0;  // anything a worker still runs of an abandoned job is ignored when it comes back
  }

  // Rank 0's own evaluations: done by its threads, collected here.
  struct LocalDone {
    size_t index;
    std::string bytes;
    std::exception_ptr error;
  };
  struct Local {
    std::mutex mutex;
    std::vector<LocalDone> done;
    int in_flight = 0;
  } local;
  Doorbell bell;
  // The local tasks refer to `job` and `local`: leaving (also by an exception) waits for them.
  struct WaitForLocal {
    Local& local;
    Doorbell& bell;
    ~WaitForLocal() {
      for (;;) {
        {
          std::lock_guard<std::mutex> lock(local.mutex);
          if (local.in_flight == 0) return;
        }
        bell.wait(kPollSeconds);
      }
    }
  } wait_for_local{local, bell};

  size_t next = 0, done = 0;
  int local_in_flight = 0;  // as this thread counts them (local.in_flight drops when a task ends)
  auto finished = [&](size_t index, std::string bytes) {
    results[index] = std::move(bytes);
    ++done;
    if (on_progress) on_progress(done);
  };

  while (done < n) {
    // Hand out items to free threads, rank 0's first (no message needed).
    while (next < n && local_in_flight < local_.size()) {
      const size_t i = next++;
      ++local_in_flight;
      {
        std::lock_guard<std::mutex> lock(local.mutex);
        ++local.in_flight;
      }
      local_.submit([&, i] {
        LocalDone d{i, {}, nullptr};
        try {
          d.bytes = job.evaluate_local(i);
        } catch (...) {
          d.error = std::current_exception();
        }
        // Ring before letting go of the lock: once in_flight is 0, run() may return and the
        // bell with it.
        std::lock_guard<std::mutex> lock(local.mutex);
        local.done.push_back(std::move(d));
        --local.in_flight;
        bell.ring();
      });
    }
    for (Worker& w : workers_)
      while (next < n && w.in_flight < w.capacity) {
        const size_t i = next++;
        if (w.in_flight == 0) w.last_heard = now_s();  // its silence counts from now
        t.send(w.rank, kTask, WireWriter().pod(id).pod(uint64_t(i)).text(job.encode_item(i)).take());
        ++w.in_flight;
      }

    bool any = false;
    Message m;
    while (t.receive(&m)) {
      any = true;
      if (m.source < 1 || m.source >= session_.size()) continue;
      Worker& w = worker(m.source);
      w.last_heard = now_s();
      WireReader in(m.bytes);
      if (m.tag == kResult) {
        const uint64_t job_id = in.pod<uint64_t>(), index = in.pod<uint64_t>();
        if (job_id != id || index >= n) continue;
        --w.in_flight;
        finished(size_t(index), in.text());
      } else if (m.tag == kFailure) {
        const uint64_t job_id = in.pod<uint64_t>(), index = in.pod<uint64_t>();
        const std::string what = in.text();
        if (job_id != id) continue;
        throw std::runtime_error("worker rank " + std::to_string(w.rank) + " on " + w.host + ": item " +
                                 std::to_string(index) + ": " + what);
      }
    }
    std::vector<LocalDone> mine;
    {
      std::lock_guard<std::mutex> lock(local.mutex);
      mine.swap(local.done);
    }
    for (LocalDone& d : mine) {
      --local_in_flight;
      any = true;
      if (d.error) std::rethrow_exception(d.error);
      finished(d.index, std::move(d.bytes));
    }
    t.progress();
    if (done == n) break;
    const double now = now_s();
    for (const Worker& w : workers_)
      if (w.in_flight > 0 && now - w.last_heard > timeout_)
        lose(w, "has sent nothing for " + std::to_string(int(timeout_)) + " s while evaluating (--mpi-timeout)");
    if (!any) bell.wait(kPollSeconds);
  }
  return results;
}

}  // namespace evo::dist
