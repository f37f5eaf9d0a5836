#pragma once
// Where a number came from: the commit the code was built from and the machine
// class it ran on, written beside every summary (docs/figures.md, "Provenance").
#include <string>

namespace granular {

[[nodiscard]] std::string build_commit();   // git describe --always --dirty at build time
[[nodiscard]] std::string machine_class();  // CPU model and core count, no host names or paths
[[nodiscard]] std::string utc_timestamp();  // ISO 8601, seconds
// CPU seconds this process has used (user + system). Beside a wall time it
// tells a slow cycle from a process that was paused or shared its core.
[[nodiscard]] double process_cpu_seconds();

}  // namespace granular
