#include "trainer/rl/communicator.h"

#include <cstdlib>

#include "core/rng.h"

#ifdef PARKRL_HAVE_MPI
#include "trainer/rl/mpi_communicator.h"
#endif

namespace parkrl {

Communicator& single_process() {
  static SingleProcess one;
  return one;
}

uint64_t rank_seed(uint64_t run_seed, int rank) {
  return rank == 0 ? run_seed : Rng::stream(run_seed, 0x7a9c'0000ULL + static_cast<uint64_t>(rank)).next_u64();
}

namespace {
// mpirun (OpenMPI, MPICH, PMIx) and srun set one of these in every rank.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_STEP_NUM_TASKS"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}
}  // namespace

Communicator& process_communicator() {
#ifdef PARKRL_HAVE_MPI
  if (launched_by_mpi()) return mpi_world();
#endif
  return single_process();
}

void abort_job(int status) {
#ifdef PARKRL_HAVE_MPI
  if (launched_by_mpi()) mpi_abort(status);
#endif
  (void)status;
}

}  // namespace parkrl
