#include "host/mpi/ranks.h"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <string>

#include "common/input_error.h"
#include "common/printf.h"

#ifdef CODI_WITH_MPI
#include <mpi.h>
#endif

namespace codi {

namespace {

long EnvNumber(const char* name) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : -1;
}

// The rank and size an MPI launcher (OpenMPI's mpirun, Slurm's srun through PMIx or PMI)
// gives its processes, -1 when none started this one.
long LauncherRank() {
  for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"}) {
    if (EnvNumber(v) >= 0) return EnvNumber(v);
  }
  return -1;
}
#ifndef CODI_WITH_MPI
long LauncherSize() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_NTASKS"}) {
    if (EnvNumber(v) >= 0) return EnvNumber(v);
  }
  return -1;
}
#endif

Ranks* launched = nullptr;

}  // namespace

int ExitStatus(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const UsageError&) {
    return 2;
  } catch (const QuietExit& q) {
    return q.status;
  } catch (...) {
    return 1;
  }
}

Ranks& Ranks::One() {
  static Ranks one;
  return one;
}

Ranks* Ranks::IfLaunched() { return launched; }

Ranks& Ranks::Launched() {
  static Ranks ranks;
  if (launched) return *launched;
  launched = &ranks;
  if (LauncherRank() < 0) return ranks;
#ifdef CODI_WITH_MPI
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  ranks.mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &ranks.rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks.size_);
#else
  if (LauncherSize() > 1 || LauncherRank() > 0) {
    if (LauncherRank() > 0) throw QuietExit{2};
    throw UsageError(
        "this codi was built without MPI (no MPI development files when it was configured), so "
        "it runs on one rank; install libopenmpi-dev and build again");
  }
#endif
  return ranks;
}

Ranks::Range Ranks::ShareOf(std::size_t n, int r, int ranks) {
  const std::size_t k = static_cast<std::size_t>(ranks), i = static_cast<std::size_t>(r);
  const std::size_t base = n / k, extra = n % k;
  Range out;
  out.first = i * base + (i < extra ? i : extra);
  out.last = out.first + base + (i < extra ? 1 : 0);
  return out;
}

void Ranks::GatherBytes(const void* mine, std::size_t item, std::size_t n, void* all) {
#ifdef CODI_WITH_MPI
  if (n * item > static_cast<std::size_t>(INT_MAX)) {
    throw std::invalid_argument("Ranks::AllGather: more than 2 GB in one gather");
  }
  std::vector<int> counts, displs;
  for (int r = 0; r < size_; ++r) {
    const Range s = Share(n, r);
    counts.push_back(static_cast<int>(s.size() * item));
    displs.push_back(static_cast<int>(s.first * item));
  }
  const double t0 = MPI_Wtime();
  MPI_Barrier(MPI_COMM_WORLD);
  const double t1 = MPI_Wtime();
  traffic_.wait_seconds += t1 - t0;
  MPI_Allgatherv(mine, counts[static_cast<std::size_t>(rank_)], MPI_BYTE, all, counts.data(),
                 displs.data(), MPI_BYTE, MPI_COMM_WORLD);
  traffic_.seconds += MPI_Wtime() - t1;
  traffic_.calls += 2;
  traffic_.bytes += static_cast<double>(n * item);
#else
  (void)mine;
  (void)item;
  (void)n;
  (void)all;
#endif
}

void Ranks::Agreed(const std::function<void()>& setup) {
  std::exception_ptr error;
  try {
    setup();
  } catch (...) {
    error = std::current_exception();
  }
  if (size_ > 1) {
#ifdef CODI_WITH_MPI
    int mine = error ? rank_ : size_, lowest = size_;
    MPI_Allreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    if (lowest == size_) return;
    int status = error ? ExitStatus(error) : 0;
    MPI_Bcast(&status, 1, MPI_INT, lowest, MPI_COMM_WORLD);
    agreed_failure_ = true;
    if (rank_ != lowest) throw QuietExit{status};
#endif
  }
  if (error) {
    agreed_failure_ = true;
    std::rethrow_exception(error);
  }
}

void Ranks::CheckSame(std::uint64_t value, const char* what) {
  if (size_ == 1) return;
#ifdef CODI_WITH_MPI
  std::uint64_t lo = 0, hi = 0;
  const double t0 = MPI_Wtime();
  MPI_Allreduce(&value, &lo, 1, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(&value, &hi, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  traffic_.seconds += MPI_Wtime() - t0;
  traffic_.calls += 2;
  traffic_.bytes += 16.0 * size_;
  if (lo != hi) {
    throw std::runtime_error(std::string("the ranks disagree on ") + what +
                             " (are they running the same codi build?)");
  }
#else
  (void)value;
  (void)what;
#endif
}

std::string Ranks::TrafficLine(const std::string& command, long batches) const {
  const double n = static_cast<double>(std::max(1L, batches));
  return Printf(
      "%s: %d ranks, %ld collective calls; a batch: %.1f kB gathered in %.3f ms, "
      "%.2f ms waiting for the slowest rank\n",
      command.c_str(), size_, traffic_.calls, traffic_.bytes / n / 1e3, traffic_.seconds / n * 1e3,
      traffic_.wait_seconds / n * 1e3);
}

void Ranks::Abort(int status) {
#ifdef CODI_WITH_MPI
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  std::exit(status);
}

void Ranks::Finish() {
#ifdef CODI_WITH_MPI
  if (launched && launched->mpi_) {
    int done = 0;
    MPI_Finalized(&done);
    if (!done) MPI_Finalize();
  }
#endif
}

}  // namespace codi
