// ranks.h: the processes one codi command runs on. Launched by mpirun or srun, they are the
// ranks of MPI_COMM_WORLD; otherwise (and in a build without MPI) the one process. A command
// that spreads a batch of lanes gives each rank a contiguous, balanced share (Share), runs its
// own on its own engine and gathers every rank's results to every rank (AllGather). Every rank
// computes everything else itself from the same inputs, so only results cross the wire.
#ifndef CODI_HOST_MPI_RANKS_H_
#define CODI_HOST_MPI_RANKS_H_

#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace codi {

// Thrown on a rank that stops because another rank failed (Ranks::Agreed): its exit status,
// with nothing to print.
struct QuietExit {
  int status;
};

class Ranks {
 public:
  // The ranks this process was launched among; MPI is started on the first call when the
  // environment says an MPI launcher started it. A build without MPI launched on several ranks
  // throws UsageError on rank 0 and QuietExit{2} on the others.
  static Ranks& Launched();
  // One process, no MPI: for tests and the commands that do not spread their work.
  static Ranks& One();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool root() const { return rank_ == 0; }

  // Rank r's share of n items: [first, last), contiguous, the first n % size ranks one more.
  struct Range {
    std::size_t first = 0, last = 0;
    std::size_t size() const { return last - first; }
  };
  static Range ShareOf(std::size_t n, int r, int ranks);
  Range Share(std::size_t n, int r) const { return ShareOf(n, r, size_); }
  Range Share(std::size_t n) const { return ShareOf(n, rank_, size_); }
  // The largest share of n items (the lanes an engine needs for its rank's share).
  std::size_t MaxShare(std::size_t n) const {
    return (n + static_cast<std::size_t>(size_) - 1) / static_cast<std::size_t>(size_);
  }

  // Every rank's share of n items (mine: this rank's, Share(n) of them) on every rank, in order.
  template <class T>
  std::vector<T> AllGather(const std::vector<T>& mine, std::size_t n);

  // Runs setup on every rank and agrees on the outcome: when it throws on any rank, the lowest
  // such rank rethrows its exception (the one message) and every other rank throws QuietExit
  // with that exception's exit status (ExitStatus), so that all ranks stop alike, without a hang.
  void Agreed(const std::function<void()>& setup);
  // Throws std::runtime_error unless value is the same on every rank.
  void CheckSame(std::uint64_t value, const char* what);
  // Ends every rank of the job with status (after an error outside Agreed).
  [[noreturn]] void Abort(int status);
  // The ranks if Launched has been called, else null (the exit path asks without starting MPI).
  static Ranks* IfLaunched();
  // Whether the exception being handled is one Agreed rethrew (every rank stops alike) rather
  // than one only this rank met after setup (which must end the job: Abort).
  bool agreed_failure() const { return agreed_failure_; }
  // Ends MPI (when started); called once, at the program's end.
  static void Finish();

  // What crossed the wire: collective calls, bytes gathered, and seconds (MPI_Wtime) spent
  // waiting for the other ranks to reach a gather (a barrier first: the batch's imbalance) and
  // in the collectives themselves.
  struct Traffic {
    long calls = 0;
    double bytes = 0;
    double wait_seconds = 0;
    double seconds = 0;
  };
  // One line for a run's end: the ranks, the traffic, and per batch (batches of them).
  std::string TrafficLine(const std::string& command, long batches) const;

 private:
  Ranks() = default;
  void GatherBytes(const void* mine, std::size_t item, std::size_t n, void* all);

  int rank_ = 0, size_ = 1;
  [[maybe_unused]] bool mpi_ = false;  // MPI started (a build with MPI)
  bool agreed_failure_ = false;
  Traffic traffic_;
};

// The exit status codi gives an exception: 2 for a usage error, a QuietExit's own, else 1.
int ExitStatus(const std::exception_ptr& e);

template <class T>
std::vector<T> Ranks::AllGather(const std::vector<T>& mine, std::size_t n) {
  static_assert(std::is_trivially_copyable<T>::value, "AllGather sends bytes");
  if (mine.size() != Share(n).size()) {
    throw std::invalid_argument("Ranks::AllGather: this rank's share is not Share(n)");
  }
  if (size_ == 1) return mine;
  std::vector<T> all(n);
  GatherBytes(mine.data(), sizeof(T), n, all.data());
  return all;
}

}  // namespace codi

#endif  // CODI_HOST_MPI_RANKS_H_
