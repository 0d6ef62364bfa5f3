#include "bondc/campaign/ranks.h"

#include <mpi.h>

#include <cstdlib>

namespace bondc::campaign {

namespace {

// Set by the launchers OpenMPI, MPICH/Hydra and Slurm support.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

}  // namespace

struct Ranks::Window {
  MPI_Win win;
  long* counter = nullptr;
};

Ranks::Ranks(int* argc, char*** argv) {
  if (!launched_by_mpi()) return;
  MPI_Init(argc, argv);
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Ranks::~Ranks() {
  stop();
  if (mpi_) MPI_Finalize();
}

void Ranks::barrier() {
  if (mpi_) MPI_Barrier(MPI_COMM_WORLD);
}

int Ranks::broadcast(int value) {
  if (mpi_) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

int Ranks::count(bool flag) {
  int mine = flag ? 1 : 0, all = mine;
  if (mpi_) MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

void Ranks::start(std::size_t count) {
  count_ = count;
  local_next_ = 0;
  if (!mpi_) return;
  window_ = std::make_unique<Window>();
  MPI_Win_allocate(rank_ == 0 ? MPI_Aint(sizeof(long)) : 0, sizeof(long), MPI_INFO_NULL, MPI_COMM_WORLD,
                   &window_->counter, &window_->win);
  if (rank_ == 0) *window_->counter = 0;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win_lock_all(0, window_->win);
}

std::optional<std::size_t> Ranks::next() {
  if (!mpi_) return local_next_ < count_ ? std::optional<std::size_t>(local_next_++) : std::nullopt;
  const long one = 1;
  long got = 0;
  MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, window_->win);
  MPI_Win_flush(0, window_->win);
  return std::size_t(got) < count_ ? std::optional<std::size_t>(std::size_t(got)) : std::nullopt;
}

std::size_t Ranks::handed_out() {
  if (!mpi_) return local_next_;
  long got = 0;
  const long none = 0;
  MPI_Fetch_and_op(&none, &got, MPI_LONG, 0, 0, MPI_NO_OP, window_->win);
  MPI_Win_flush(0, window_->win);
  return std::size_t(got) < count_ ? std::size_t(got) : count_;
}

void Ranks::stop() {
  if (!mpi_ || !window_) return;
  MPI_Win_unlock_all(window_->win);
  MPI_Win_free(&window_->win);
  window_.reset();
}

}  // namespace bondc::campaign
