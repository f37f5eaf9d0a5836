#pragma once
// Units of the whole code, defined once.
//
// Lengths in mean sphere diameters D, accelerations in g, so that
//   time      in sqrt(D/g),
//   velocity  in sqrt(g D),
//   mass      in the mass of one sphere of diameter D (equal-mass default).
// The vertical axis is z; gravity points to -z. Every output column and dataset
// names its unit in these terms (README.md, "Units").

namespace granular {

inline constexpr double gravity = 1.0;  // g, in units of g
inline constexpr double pi = 3.14159265358979323846;

}  // namespace granular
