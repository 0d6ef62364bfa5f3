#pragma once
/// @file
/// The processes of a campaign. Under an MPI launcher (`mpirun -np N`,
/// Slurm's `srun`) they are the MPI ranks; otherwise there is one, and MPI
/// is not initialised at all. Runs are handed out dynamically: a shared
/// counter on rank 0 (an MPI window, MPI_Fetch_and_op), which every rank
/// increments when it is free, so ranks that get short runs take more of
/// them and nobody waits for a scheduler. Which rank runs what does not
/// change any result (run_plan.h).

#include <cstddef>
#include <memory>
#include <optional>

namespace bondc::campaign {

class Ranks {
 public:
  /// Initialises MPI when a launcher started this process.
  Ranks(int* argc, char*** argv);
  ~Ranks();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  void barrier();
  /// Rank 0's `value`, on every rank.
  int broadcast(int value);
  /// The number of ranks reporting `flag` (e.g. a failure), on every rank.
  int count(bool flag);

  /// Hands out 0, 1, ..., count - 1, each to one rank; collective.
  void start(std::size_t count);
  /// The next index for this rank, or nullopt when all are taken.
  std::optional<std::size_t> next();
  /// How many indices have been handed out so far (all ranks).
  std::size_t handed_out();
  /// Collective; after the last next().
  void stop();

 private:
  struct Window;  // the counter's MPI window (ranks.cpp)
  bool mpi_ = false;
  int rank_ = 0, size_ = 1;
  std::size_t count_ = 0, local_next_ = 0;
  std::unique_ptr<Window> window_;
};

}  // namespace bondc::campaign
