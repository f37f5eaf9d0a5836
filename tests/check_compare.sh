#!/usr/bin/env bash
# make compare must find a regenerated tree equal to the committed one the
# same, and name a wavelength beyond its tolerance and a changed verdict; the
# committed tree beside itself is refused.
#
#   tests/check_compare.sh SOURCE_DIR BUILD_DIR   (CTest: compare_names_what_differs)
set -euo pipefail
source_dir=$(cd "$1" && pwd)
compare="$(cd "$2" && pwd)/experiments/compare"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cd "$source_dir"
# The files compare reads, committed ones only (not the runs in progress beside them).
for file in fig1/summary.csv fig4/tgtd.csv one_ball/summary.csv fig2/verdict.csv; do
  mkdir -p "$scratch/regenerated/$(dirname "$file")"
  cp "data/$file" "$scratch/regenerated/$file"
done

if ! "$compare" --committed data --regenerated "$scratch/regenerated" > "$scratch/same.log"; then
  cat "$scratch/same.log"; echo "check_compare: a copy of the committed tree does not compare the same"; exit 1
fi
grep -q " 0 different" "$scratch/same.log" || { cat "$scratch/same.log"; echo "check_compare: no '0 different'"; exit 1; }

# Panel (b)'s lambda* 20 % longer, and Figure 2's first verdict flipped.
awk -F, -v OFS=, '/^#/ { print; next } !h { for (i = 1; i <= NF; ++i) if ($i == "lambda_star") c = i; h = 1; print; next }
  $1 == "b" { $c = $c * 1.2 } { print }' data/fig1/summary.csv > "$scratch/regenerated/fig1/summary.csv"
awk '!done && /,differs,/ { sub(/,differs,/, ",agrees,"); done = 1 } !done && /,agrees,/ { sub(/,agrees,/, ",differs,"); done = 1 } { print }' \
  data/fig2/verdict.csv > "$scratch/regenerated/fig2/verdict.csv"
if "$compare" --committed data --regenerated "$scratch/regenerated" > "$scratch/changed.log"; then
  cat "$scratch/changed.log"; echo "check_compare: a changed tree compares the same"; exit 1
fi
grep -q '^| b | .*\*\*differs\*\*: λ\* by 20.0 %' "$scratch/changed.log" || { cat "$scratch/changed.log"; echo "check_compare: panel b not named"; exit 1; }
grep -q '\*\*differs\*\*: verdict' "$scratch/changed.log" || { cat "$scratch/changed.log"; echo "check_compare: the verdict not named"; exit 1; }
# The committed tree beside itself is refused, and writes nothing into it.
if "$compare" --committed data --regenerated ./data > "$scratch/self.log" 2>&1 || [ -e data/compare.md ]; then
  cat "$scratch/self.log"; echo "check_compare: the committed tree was compared with itself"; exit 1
fi
echo "check_compare: the same tree compares the same; a longer wavelength and a changed verdict are named;" \
  "a tree beside itself is refused"
