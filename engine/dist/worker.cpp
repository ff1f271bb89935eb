// A worker rank's loop (MpiSession::serve): its main thread talks to rank 0, its evaluation
// threads run the items. It holds at most as many items as it has threads (rank 0 sends no
// more), so an item waits for nothing but a free thread.
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <vector>

#include "dist/eval_threads.h"
#include "dist/job_kinds.h"
#include "dist/mpi_session.h"
#include "dist/wire.h"

namespace evo::dist {

namespace {
// How often a busy worker tells rank 0 it is alive; rank 0's timeout is many of these.
constexpr double kBeatSeconds = 0.5;
// The loop's period when nothing happens: a task waits at most this long to be picked up.
// Each wake costs some 20 us of a core (measured: an idle worker polling every 0.5 ms took
// 4.7 % of one), so an idle worker, whose next task comes only with the next generation or
// job, looks less often than a busy one or one that has just sent a result, whose next task
// answers it.
constexpr double kBusyPollSeconds = 0.0005;
constexpr double kIdlePollSeconds = 0.005;
constexpr double kBusyAfterSeconds = 0.05;  // "just": a result or a message this recently
}  // namespace

int MpiSession::serve(const JobKinds& kinds) {
  std::unique_ptr<EvalThreads> threads;
  Doorbell bell;
  std::mutex outbox_mutex;
  std::vector<std::pair<int, std::string>> outbox;  // tag, bytes, filled by the evaluation threads
  uint64_t job = 0;
  std::shared_ptr<const EvaluateItem> evaluate;
  std::string context_error;  // why this job's context could not be used
  int in_flight = 0;
  auto last_sent = std::chrono::steady_clock::now(), last_busy = last_sent;

  for (bool stop = false; !stop;) {
    bool busy = false;
    Message m;
    while (!stop && transport_.receive(&m, 0)) {
      busy = true;
      WireReader in(m.bytes);
      switch (m.tag) {
        case kSetup: {
          const int n = in.pod<int>();
          if (!threads) threads = std::make_unique<EvalThreads>(n);
          transport_.send(0, kHello, WireWriter().pod(threads->size()).text(host_).take());
          break;
        }
        case kContext: {
          job = in.pod<uint64_t>();
          const std::string kind = in.text();
          const std::string bytes = in.text();
          evaluate.reset();
          context_error.clear();
          const auto k = kinds.make.find(kind);
          try {
            if (k == kinds.make.end()) throw std::runtime_error("no job kind \"" + kind + "\"");
            evaluate = k->second(bytes);
          } catch (const std::exception& e) {
            context_error = e.what();
          }
          break;
        }
        case kTask: {
          const uint64_t task_job = in.pod<uint64_t>();
          const uint64_t index = in.pod<uint64_t>();
          auto item = std::make_shared<std::string>(in.text());
          if (!threads || !evaluate || task_job != job) {
            const std::string why = !context_error.empty() ? context_error : "a task arrived before its job";
            transport_.send(0, kFailure, WireWriter().pod(task_job).pod(index).text(why).take());
            break;
          }
          ++in_flight;
          threads->submit([&, evaluate = evaluate, task_job, index, item] {
            WireWriter out;
            int tag = kResult;
            try {
              out.pod(task_job).pod(index).text((*evaluate)(*item));
            } catch (const std::exception& e) {
              tag = kFailure;
              out.pod(task_job).pod(index).text(e.what());
            }
            {
              std::lock_guard<std::mutex> lock(outbox_mutex);
              outbox.emplace_back(tag, out.take());
            }
            bell.ring();
          });
          break;
        }
        case kStop: stop = true; break;
        default: break;
      }
    }
    std::vector<std::pair<int, std::string>> ready;
    {
      std::lock_guard<std::mutex> lock(outbox_mutex);
      ready.swap(outbox);
    }
    for (auto& [tag, bytes] : ready) {
      transport_.send(0, tag, std::move(bytes));
      --in_flight;
      busy = true;
      last_sent = std::chrono::steady_clock::now();
    }
    const auto now = std::chrono::steady_clock::now();
    if (in_flight > 0 && std::chrono::duration<double>(now - last_sent).count() > kBeatSeconds) {
      transport_.send(0, kBeat, "");
      last_sent = now;
    }
    transport_.progress();
    if (busy) last_busy = now;
    const bool lively = in_flight > 0 || std::chrono::duration<double>(now - last_busy).count() < kBusyAfterSeconds;
    if (!busy && !stop) bell.wait(lively ? kBusyPollSeconds : kIdlePollSeconds);
  }
  threads.reset();  // waits for anything still running (nothing, unless rank 0 gave up on a job)
  return finish(0);
}

}  // namespace evo::dist
