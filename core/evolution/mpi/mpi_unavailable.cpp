// joinJob() of a gac built without MPI (CMake found no MPI; see thirdparty/openmpi).

#include <stdexcept>

#include "core/evolution/mpi/mpi_job.hpp"

namespace gac::evolution::mpi {

std::unique_ptr<Job> joinJob() {
  throw std::runtime_error(
      "this gac was built without MPI: install Open MPI (libopenmpi-dev openmpi-bin, as scripts/install-deps "
      "does) and build again");
}

}  // namespace gac::evolution::mpi
