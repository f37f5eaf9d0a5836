#pragma once
// A run that begins from another run's final state, as an experiment ramps its
// drive: the spheres of the run whose checkpoint is `from`, at its final time,
// become the state at t = 0 of a run of `scene` (another Gamma, or f*), written
// as that run's first checkpoint so that the runner resumes from it as from any
// other (run.hpp). Every pending event is predicted afresh under the new drive.
//
// Why the final time must be a whole number of drive periods of the old run:
// the plate is then at mid-stroke moving up, where a run of any drive starts
// (drive.hpp), so the plate's height is continuous across the change (0 on both
// sides) and only its speed changes, as when an experiment's amplitude is
// stepped between cycles. Positions and velocities are brought to that time;
// spins, radii, masses and identities are kept; contact times move with the
// clock (the TC rule sees the same history).
//
// Throws std::runtime_error naming the files when the two scenes differ in the
// spheres or the box (layer.*), or the final time is not a whole number of
// periods; the checkpoint `from` is validated as any resumed one is.
#include <functional>
#include <string>

#include "model/engine/scene.hpp"
#include "model/io/hdf5_file.hpp"

namespace granular {

// extra adds the caller's groups to the new checkpoint (a layer record), as
// save_checkpoint's does; this first checkpoint also gets the attributes
// continued_from (the path given) and continued_from_time (its final time,
// sqrt(D/g)), which the run's later checkpoints do not keep: a driver records
// the origin in its provenance (sweep.cpp does).
void write_continuation(const std::string& from, const Scene& scene, const std::string& checkpoint,
                        const std::function<void(H5File&)>& extra = {});

}  // namespace granular
