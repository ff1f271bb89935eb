// evolve and train under mpirun on this machine: the same files as a run on threads whatever
// the number of ranks; a killed or silent worker ends the run with the last complete
// generation on disk, and --resume (any ranks, or none) continues as an unbroken run; ranks
// of different builds stop before any work.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include "assets.h"
#include "core/atomic_file.h"
#include "evolve/checkpoint.h"
#include "run_command.h"
#include "scratch_dir.h"

namespace {

namespace fs = std::filesystem;

using Result = evo::test::CommandResult;

Result run(const std::string& command) { return evo::test::run_command(command); }

std::string evq() { return EVQ_BINARY; }

// One machine: more ranks than cores (--oversubscribe), and as root Open MPI wants consent.
// Under AddressSanitizer (make test-asan) leak checking is off for the ranks: Open MPI's
// runtime keeps allocations to the end by design, and LeakSanitizer would fail every rank.
std::string mpiexec() {
  return "ASAN_OPTIONS=\"${ASAN_OPTIONS}:detect_leaks=0\" " + std::string(EVQ_MPIEXEC) +
         " --allow-run-as-root --oversubscribe ";
}
std::string mpirun(int ranks) { return mpiexec() + "-np " + std::to_string(ranks) + " "; }

bool have_mpirun() { return fs::exists(EVQ_BINARY) && fs::exists(EVQ_MPIEXEC); }

using evo::test::asset;

// generations.csv without its wall-clock columns (evals_per_s, seconds), which vary run to run.
std::string csv_without_timing(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  std::vector<bool> keep;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    if (keep.empty())
      for (const std::string& c : cells) keep.push_back(c != "evals_per_s" && c != "seconds");
    for (size_t i = 0; i < cells.size(); ++i)
      if (i < keep.size() && keep[i]) out += cells[i] + ",";
    out += "\n";
  }
  return out;
}

// Everything of a stage-1 run directory that is deterministic.
struct EvolveFiles {
  std::string best, first_of_population, csv;
  uint64_t population = 0;
  int generation = -1;
};
EvolveFiles evolve_files(const std::string& dir) {
  EvolveFiles f;
  f.best = evo::read_file(dir + "/best.creature.json");
  if (fs::exists(dir + "/population/000.creature.json"))
    f.first_of_population = evo::read_file(dir + "/population/000.creature.json");
  f.csv = csv_without_timing(evo::read_file(dir + "/generations.csv"));
  const evo::EvolutionState st = evo::load_checkpoint(dir + "/checkpoint.json");
  f.population = evo::population_hash(st.population);
  f.generation = st.generation;
  return f;
}
void expect_same(const EvolveFiles& a, const EvolveFiles& b, const std::string& what) {
  EXPECT_EQ(a.generation, b.generation) << what;
  EXPECT_EQ(a.population, b.population) << what;
  EXPECT_EQ(a.best, b.best) << what;
  EXPECT_EQ(a.first_of_population, b.first_of_population) << what;
  EXPECT_EQ(a.csv, b.csv) << what;
}

// A stage-2 run directory has no wall-clock field: every byte is deterministic.
std::string train_files(const std::string& dir) {
  return evo::read_file(dir + "/best.creature.json") + evo::read_file(dir + "/generations.csv") +
         evo::read_file(dir + "/checkpoint.json");
}

// The process of rank `rank` of the job whose command line mentions `marker`; 0 if none.
int rank_pid(const std::string& marker, int rank) {
  const std::string want = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmd(e.path() / "cmdline"), env(e.path() / "environ");
    std::stringstream c, v;
    c << cmd.rdbuf();
    v << env.rdbuf();
    if (c.str().find(marker) == std::string::npos || c.str().find("mpirun") != std::string::npos) continue;
    std::string vars = v.str();
    for (size_t at = 0; at < vars.size();) {
      const size_t end = vars.find('\0', at);
      if (vars.substr(at, end - at) == want) return std::stoi(name);
      if (end == std::string::npos) break;
      at = end + 1;
    }
  }
  return 0;
}

// Ends what is left of a job (a test that failed half-way must not wait for 1000 generations);
// declared after the job's future, so it runs before the future waits.
struct KillJobOnExit {
  std::string marker;
  ~KillJobOnExit() {
    for (int rank = 0; rank < 5; ++rank)
      if (const int pid = rank_pid(marker, rank)) ::kill(pid, SIGKILL);
  }
};

// The generation the checkpoint in `dir` holds, or -1 while there is none.
int saved_generation(const std::string& dir) {
  try {
    return evo::load_checkpoint(dir + "/checkpoint.json").generation;
  } catch (...) {
    return -1;
  }
}

bool temp_files_in(const std::string& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

TEST(EvolveUnderMpirun, EndsWithTheThreadedRunsFilesForOneTwoThreeAndFiveRanks) {
  if (!have_mpirun()) GTEST_SKIP() << "evoquarium or mpirun missing";
  const evo::test::ScratchDir d("mpi_evolve");
  const std::string common = " evolve --population 10 --generations 3 --steps 80 --seed 3";
  ASSERT_EQ(run(evq() + common + " --threads 2 --out " + d.file("threads")).code, 0);
  const EvolveFiles reference = evolve_files(d.file("threads"));
  EXPECT_EQ(reference.generation, 2);
  for (const auto& [ranks, threads] : std::vector<std::pair<int, int>>{{1, 1}, {2, 1}, {3, 2}, {5, 1}}) {
    const std::string dir = d.file("np" + std::to_string(ranks));
    const Result r = run(mpirun(ranks) + evq() + common + " --threads " + std::to_string(threads) + " --out " + dir);
    ASSERT_EQ(r.code, 0) << r.out;
    if (ranks > 1) {
      EXPECT_NE(r.out.find(std::to_string(ranks) + " MPI ranks"), std::string::npos) << r.out;
    }
    expect_same(evolve_files(dir), reference, std::to_string(ranks) + " ranks");
  }
}

TEST(TrainUnderMpirun, EndsWithTheThreadedRunsFilesForOneTwoThreeAndFiveRanks) {
  if (!have_mpirun()) GTEST_SKIP() << "evoquarium or mpirun missing";
  const evo::test::ScratchDir d("mpi_train");
  // train's defaults: generated paths every generation, bend outputs, the validation champion.
  const std::string common = " train --creature " + asset("creatures/darter.creature.json") +
                             " --curriculum-length 3 --population 8 --generations 3 --steps 150 --seed 4";
  ASSERT_EQ(run(evq() + common + " --threads 2 --out " + d.file("threads")).code, 0);
  const std::string reference = train_files(d.file("threads"));
  for (const auto& [ranks, threads] : std::vector<std::pair<int, int>>{{1, 2}, {2, 1}, {3, 1}, {5, 1}}) {
    const std::string dir = d.file("np" + std::to_string(ranks));
    const Result r = run(mpirun(ranks) + evq() + common + " --threads " + std::to_string(threads) + " --out " + dir);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_EQ(train_files(dir), reference) << ranks << " ranks";
  }
}

TEST(MpirunFaults, AWorkerKilledMidGenerationEndsTheRunAndAThreadedResumeContinuesExactly) {
  if (!have_mpirun()) GTEST_SKIP() << "evoquarium or mpirun missing";
  const evo::test::ScratchDir d("mpi_kill");
  const std::string dir = d.file("run");
  const std::string common = " evolve --population 12 --steps 400 --seed 9";
  auto job = std::async(std::launch::async, [&] {
    return run(mpirun(3) + evq() + common + " --generations 1000 --threads 1 --out " + dir);
  });
  const KillJobOnExit cleanup{dir};
  // Once a generation is on disk, kill worker rank 1 (with SIGKILL: it cannot tidy up).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int pid = 0;
  while (std::chrono::steady_clock::now() < deadline && (saved_generation(dir) < 1 || !(pid = rank_pid(dir, 1))))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GT(pid, 0) << "no generation saved or no rank 1 found";
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  const Result r = job.get();
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("rank 1"), std::string::npos) << r.out;  // Open MPI's mpirun names it
  const int saved = saved_generation(dir);
  ASSERT_GE(saved, 1) << r.out;
  ASSERT_LT(saved, 999) << "the run ended before the kill";
  // (No check for temporary files here: mpirun's SIGTERM may reach rank 0 while it writes one;
  // the real files are renamed into place whole, and those are what the resume reads.)

  // Resumed on threads, to two generations past the break, as an unbroken run of that length.
  const std::string until = " --generations " + std::to_string(saved + 3);
  ASSERT_EQ(run(evq() + " evolve --resume --threads 2" + until + " --out " + dir).code, 0);
  ASSERT_EQ(run(evq() + common + until + " --threads 2 --out " + d.file("unbroken")).code, 0);
  expect_same(evolve_files(dir), evolve_files(d.file("unbroken")), "resumed after a kill");
}

TEST(MpirunFaults, ATrainingWorkerThatStopsAnsweringEndsTheRunWithOneLineNamingItAndResumeContinues) {
  if (!have_mpirun()) GTEST_SKIP() << "evoquarium or mpirun missing";
  const evo::test::ScratchDir d("mpi_stop");
  const std::string dir = d.file("run");
  const std::string common = " train --creature " + asset("creatures/darter.creature.json") + " --path " +
                             asset("paths/s-curve.path.json") +
                             " --curriculum 0 --layout paper --k4 0 --population 10 --steps 600 --seed 6";
  auto job = std::async(std::launch::async, [&] {
    return run(mpirun(3) + evq() + common + " --generations 1000 --threads 1 --mpi-timeout 3 --out " + dir);
  });
  const KillJobOnExit cleanup{dir};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  int pid = 0;
  while (std::chrono::steady_clock::now() < deadline &&
         (!fs::exists(dir + "/checkpoint.json") || !(pid = rank_pid(dir, 2))))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_GT(pid, 0) << "no generation saved or no rank 2 found";
  ASSERT_EQ(::kill(pid, SIGSTOP), 0);  // alive, but silent
  const auto stopped = std::chrono::steady_clock::now();
  const Result r = job.get();
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  ::kill(pid, SIGKILL);  // in case Open MPI left it (it should not)
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_GE(waited, 2.9);
  EXPECT_LT(waited, 30.0);
  // Our one line: which rank, why, and where the run stands.
  std::istringstream lines(r.out);
  int ours = 0;
  std::string said;
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("evoquarium:", 0) == 0) {
      ++ours;
      said = line;
    }
  EXPECT_EQ(ours, 1) << r.out;
  EXPECT_NE(said.find("worker rank 2 on "), std::string::npos) << said;
  EXPECT_NE(said.find("sent nothing for 3 s"), std::string::npos) << said;
  EXPECT_NE(said.find("--resume continues"), std::string::npos) << said;
  const int saved = nlohmann::json::parse(evo::read_file(dir + "/checkpoint.json"))["generation"].get<int>();
  EXPECT_NE(said.find("holds generation " + std::to_string(saved) + " complete"), std::string::npos) << said;
  EXPECT_FALSE(temp_files_in(dir));

  // Resumed on two ranks, to two generations past the break, as an unbroken threaded run.
  const std::string until = " --generations " + std::to_string(saved + 3);
  const Result resumed = run(mpirun(2) + evq() + common + " --resume --threads 1" + until + " --out " + dir);
  ASSERT_EQ(resumed.code, 0) << resumed.out;
  ASSERT_EQ(run(evq() + common + until + " --threads 2 --out " + d.file("unbroken")).code, 0);
  EXPECT_EQ(train_files(dir), train_files(d.file("unbroken")));
}

TEST(MpirunIdentity, AWorkerOfAnotherBuildStopsTheJobInOneLineBeforeAnyWork) {
  if (!have_mpirun() || !fs::exists(EVQ_DIST_PEER)) GTEST_SKIP() << "evoquarium, its peer or mpirun missing";
  const evo::test::ScratchDir d("mpi_identity");
  const std::string dir = d.file("run");
  const Result r = run(mpiexec() + "-np 1 " + evq() + " evolve --population 4 --generations 1 --steps 10 --out " + dir +
                       " : -np 1 " + EVQ_DIST_PEER);
  EXPECT_NE(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("evoquarium: rank 1 on "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("runs another build than rank 0 on "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(": executable "), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir)) << "work began";
}

}  // namespace
