#pragma once
// A snapshot of the spheres for a viewer: an HDF5 file and an XDMF 3 file that
// describes it, so that ParaView (Xdmf3ReaderS, or the older XDMF Reader) opens
// stem.xdmf as it is, spheres as points with their diameter, speed, id,
// velocity and spin, and the plate as one square.
//
// Contents of stem.h5 (units: units.hpp), spheres in increasing id, so that a
// snapshot does not depend on the engine's renumbering:
//   position [P,3] (D), velocity [P,3] (sqrt(gD)), spin [P,3] (sqrt(g/D)),
//   diameter [P] (D), speed [P] = |velocity| (sqrt(gD)), id [P] (int32),
//   vertices [P] (int32, 0..P-1: the point cells, which the Xdmf3 reader needs),
//   plate/corners [4,3] (D): (0,0,h) (L,0,h) (L,L,h) (0,L,h), h the plate height;
//   root attributes time, plate_height, plate_velocity, box (L), particles (int64).
// The periodic gas has no plate: there plate/corners, plate_height and
// plate_velocity are left out, and so is the plate in the XDMF file.
//
// Contract: every sphere is brought to time t (t >= every sphere's stamp, as
// for Simulation::positions_at); the simulation is not changed. stem.h5 is
// written first, then stem.xdmf, each atomically (atomic_file.hpp), so a
// reader finds either file old or new but never torn; the XDMF file names the
// HDF5 file by its name alone, so the pair can be moved together. Throws
// std::invalid_argument if the file name holds a ':' (XDMF's separator of
// file and dataset), and what H5File and write_atomically throw.
#include <filesystem>

#include "model/engine/simulation.hpp"

namespace granular {

// Writes stem + ".h5" and stem + ".xdmf".
void write_snapshot(const std::filesystem::path& stem, const Simulation& sim, double t);

}  // namespace granular
