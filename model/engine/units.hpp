#pragma once
// Units of the whole code, defined once.
//
// Lengths in mean sphere diameters D, accelerations in g, so that
//   time      in sqrt(D/g),
//   velocity  in sqrt(g D),
//   mass      in the mass of one sphere of diameter D (equal-mass default).
// The vertical axis is z; gravity points to -z. Every output column and dataset
// names its unit in these terms (docs/model.md, "Units").

namespace granular {

inline constexpr double gravity = 1.0;  // g, in units of g
inline constexpr double pi = 3.14159265358979323846;

// How each unit is spelt in output files: the "unit" attribute of every HDF5
// dataset the code writes. m is the mass unit above.
namespace unit {
inline constexpr const char* length = "D";
inline constexpr const char* inverse_length = "1/D";
inline constexpr const char* time = "sqrt(D/g)";
inline constexpr const char* velocity = "sqrt(gD)";
inline constexpr const char* spin = "sqrt(g/D)";
inline constexpr const char* inverse_mass = "1/m";
inline constexpr const char* inverse_inertia = "1/(m D^2)";
inline constexpr const char* energy = "m g D";
inline constexpr const char* wall_seconds = "s";  // wall-clock time, not simulated time
inline constexpr const char* one = "1";           // counts, indices, codes and ratios
}  // namespace unit

}  // namespace granular
