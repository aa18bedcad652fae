#include "hostExec.H"
#include <omp.h>

namespace sph
{
std::string HostExec::description()
{
    return "OpenMP, " + std::to_string(omp_get_max_threads()) + " threads";
}
}
