#pragma once
// The registry of the claims judged statement by statement: configs/claims.csv,
// one row per claim (claim, target, sweep, figure, title, tex, what), in the
// order that the report, the paper's claims table and make compare list them.
// Relative to the working folder, as data/ is: the drivers run in the source
// tree, make verify in a copy of it. Read with CsvTable (model/io/csv_table.hpp).
namespace granular {

inline constexpr const char* kClaimsFile = "configs/claims.csv";

}  // namespace granular
