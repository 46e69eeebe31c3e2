// The Communicator over MPI_COMM_WORLD (built only with PARKRL_MPI and an
// MPI found by CMake). MPI headers stay in mpi_communicator.cpp.
#pragma once

#include "trainer/rl/communicator.h"

namespace parkrl {

// MPI_Init on the first call (threads: MPI_THREAD_FUNNELED - only the main
// thread calls MPI; OpenMP env threads never do), MPI_Finalize at exit.
Communicator& mpi_world();
// MPI_Abort when MPI is running; returns otherwise.
void mpi_abort(int status);

}  // namespace parkrl
