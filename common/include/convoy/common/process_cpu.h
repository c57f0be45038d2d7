#pragma once
// CPU time of this process (user + system, all threads), for the executables' exit stats that
// the DDS benchmarks add up.

namespace convoy {

double process_cpu_seconds();

}  // namespace convoy
